<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>PlotLayout</name>
    <message>
        <source>"%1": missing; this is not a plot layout</source>
        <translation>„%1“ fehlt; dies ist kein Diagrammlayout</translation>
    </message>
    <message>
        <source>"%1": unknown layout schema "%2" (expected "%3")</source>
        <translation>„%1“: unbekanntes Layout-Schema „%2“ (erwartet „%3“)</translation>
    </message>
    <message>
        <source>"%1": expected "time" or "distance"</source>
        <translation>„%1“: „time“ oder „distance“ erwartet</translation>
    </message>
    <message>
        <source>"%1": expected an array of plots</source>
        <translation>„%1“: Liste von Diagrammen erwartet</translation>
    </message>
    <message>
        <source>"%1": expected an object</source>
        <translation>„%1“: Objekt erwartet</translation>
    </message>
    <message>
        <source>"%1": expected an array of channel names</source>
        <translation>„%1“: Liste von Kanalnamen erwartet</translation>
    </message>
    <message>
        <source>"%1[%2]": expected a channel name</source>
        <translation>„%1[%2]“: Kanalname erwartet</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not JSON at offset %2: %3</source>
        <translation>%1: kein JSON ab Position %2: %3</translation>
    </message>
    <message>
        <source>%1: expected a JSON object</source>
        <translation>%1: JSON-Objekt erwartet</translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelBrowser</name>
    <message>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Filter channels</source>
        <translation>Kanäle filtern</translation>
    </message>
    <message>
        <source>Onboard</source>
        <translation>Bordnetz</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Referenzwerte</translation>
    </message>
    <message>
        <source>Extra</source>
        <translation>Weitere</translation>
    </message>
    <message>
        <source>Derived</source>
        <translation>Abgeleitet</translation>
    </message>
    <message>
        <source>not a canonical channel</source>
        <translation>kein Standardkanal</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n Messwert</numerusform><numerusform>%n Messwerte</numerusform></translation>
    </message>
</context>
<context>
    <name>ridescope::LoadRideTask</name>
    <message>
        <source>Loading %1</source>
        <translation>%1 wird geladen</translation>
    </message>
</context>
<context>
    <name>ridescope::MainWindow</name>
    <message>
        <source>ridescope</source>
        <translation>ridescope</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <source>Statistics of the selected range</source>
        <translation>Statistik des gewählten Bereichs</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open ride…</source>
        <translation>Fahrt ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save layout…</source>
        <translation>Layout &amp;speichern…</translation>
    </message>
    <message>
        <source>&amp;Load layout…</source>
        <translation>Layout &amp;laden…</translation>
    </message>
    <message>
        <source>&amp;Export plots as image…</source>
        <translation>Diagramme als Bild &amp;exportieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>X axis: &amp;time</source>
        <translation>X-Achse: &amp;Zeit</translation>
    </message>
    <message>
        <source>X axis: &amp;distance</source>
        <translation>X-Achse: &amp;Strecke</translation>
    </message>
    <message>
        <source>&amp;Fit all</source>
        <translation>&amp;Alles zeigen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About ridescope</source>
        <translation>Ü&amp;ber ridescope</translation>
    </message>
    <message>
        <source>About ridescope</source>
        <translation>Über ridescope</translation>
    </message>
    <message>
        <source>ridescope %1
Customer usage profiles of two-wheeled vehicles from ride logs.</source>
        <translation>ridescope %1
Kundennutzungsprofile von Zweirädern aus Fahrtaufzeichnungen.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>%1 wird geladen…</translation>
    </message>
    <message>
        <source>Loading %1 canceled</source>
        <translation>Laden von %1 abgebrochen</translation>
    </message>
    <message>
        <source>Cursor at %1 m</source>
        <translation>Cursor bei %1 m</translation>
    </message>
    <message>
        <source>Cursor at %1 s</source>
        <translation>Cursor bei %1 s</translation>
    </message>
    <message>
        <source>%1 — ridescope</source>
        <translation>%1 — ridescope</translation>
    </message>
    <message>
        <source>Cannot open ride</source>
        <translation>Fahrt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1 could not be opened; nothing of it was loaded.</source>
        <translation>%1 konnte nicht geöffnet werden; nichts davon wurde geladen.</translation>
    </message>
    <message>
        <source>Open ride</source>
        <translation>Fahrt öffnen</translation>
    </message>
    <message>
        <source>Ride logs (%1);;All files (*)</source>
        <translation>Fahrtaufzeichnungen (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>This ride has no channel %1</source>
        <translation>Diese Fahrt hat keinen Kanal %1</translation>
    </message>
    <message>
        <source>Save layout</source>
        <translation>Layout speichern</translation>
    </message>
    <message>
        <source>Layouts (*.json)</source>
        <translation>Layouts (*.json)</translation>
    </message>
    <message>
        <source>Cannot save layout</source>
        <translation>Layout kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Load layout</source>
        <translation>Layout laden</translation>
    </message>
    <message>
        <source>Cannot load layout</source>
        <translation>Layout kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Export plots</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Grafik (*.svg)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>%1 could not be written.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>The language changes when ridescope starts next.</source>
        <translation>Die Sprache wechselt beim nächsten Start von ridescope.</translation>
    </message>
</context>
<context>
    <name>ridescope::PlotArea</name>
    <message>
        <source>Drag channels here from the channel browser</source>
        <translation>Kanäle aus der Kanalliste hierher ziehen</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>Distance [m]</source>
        <translation>Strecke [m]</translation>
    </message>
    <message>
        <source>Ride plots</source>
        <translation>Fahrtdiagramme</translation>
    </message>
    <message>
        <source>Remove trace</source>
        <translation>Kurve entfernen</translation>
    </message>
    <message>
        <source>Remove plot</source>
        <translation>Diagramm entfernen</translation>
    </message>
    <message>
        <source>Add plot</source>
        <translation>Diagramm hinzufügen</translation>
    </message>
    <message>
        <source>Fit all</source>
        <translation>Alles zeigen</translation>
    </message>
    <message>
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <source>X axis</source>
        <translation>X-Achse</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Strecke</translation>
    </message>
</context>
<context>
    <name>ridescope::RangeStatsPanel</name>
    <message>
        <source>Trace</source>
        <translation>Kurve</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>Effektivwert</translation>
    </message>
    <message>
        <source>Peak-to-peak</source>
        <translation>Spitze-Spitze</translation>
    </message>
    <message>
        <source>Select a range with Shift+drag</source>
        <translation>Bereich mit Umschalt+Ziehen wählen</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>%1 %4 to %2 %4 (%3 %4)</source>
        <translation>%1 %4 bis %2 %4 (%3 %4)</translation>
    </message>
</context>
</TS>
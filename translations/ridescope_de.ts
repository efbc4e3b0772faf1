<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>FigureExport</name>
    <message>
        <source>%1: cannot write this format (use %2)</source>
        <translation>%1: dieses Format kann nicht geschrieben werden (%2 verwenden)</translation>
    </message>
    <message>
        <source>%1: the figure could not be drawn</source>
        <translation>%1: die Abbildung konnte nicht gezeichnet werden</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg);;PDF-Dokument (*.pdf)</translation>
    </message>
</context>
<context>
    <name>FleetReport</name>
    <message>
        <source>Fleet report</source>
        <translation>Flottenbericht</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation>Fahrzeuge</translation>
    </message>
    <message>
        <source>Profiles</source>
        <translation>Profile</translation>
    </message>
    <message>
        <source>Quantiles</source>
        <translation>Quantile</translation>
    </message>
    <message>
        <source>Bootstrap resamples</source>
        <translation>Bootstrap-Stichproben</translation>
    </message>
    <message>
        <source>Bootstrap seed</source>
        <translation>Bootstrap-Startwert</translation>
    </message>
    <message>
        <source>Common mileage</source>
        <translation>Gemeinsame Laufleistung</translation>
    </message>
    <message>
        <source>Features</source>
        <translation>Merkmale</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>Merkmal</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>95-%-Intervall</translation>
    </message>
    <message>
        <source>%1 of the vehicles with Q50, Q95 and Q99 (Figure 5.3)</source>
        <translation>%1 der Fahrzeuge mit Q50, Q95 und Q99 (Abbildung 5.3)</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Gruppen</translation>
    </message>
    <message>
        <source>%1 by %2 (Figure 5.4)</source>
        <translation>%1 nach %2 (Abbildung 5.4)</translation>
    </message>
    <message>
        <source>Time at level at %1 km (Figure 5.5)</source>
        <translation>Verweildauer je Klasse bei %1 km (Abbildung 5.5)</translation>
    </message>
    <message>
        <source>Bin</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Median vehicle (s)</source>
        <translation>Median-Fahrzeug (s)</translation>
    </message>
    <message>
        <source>Sum of the vehicles (s)</source>
        <translation>Summe der Fahrzeuge (s)</translation>
    </message>
    <message>
        <source>Rainflow targets</source>
        <translation>Rainflow-Ziele</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <source>Quantile</source>
        <translation>Quantil</translation>
    </message>
    <message>
        <source>Bins</source>
        <translation>Klassen</translation>
    </message>
    <message>
        <source>Lower (N)</source>
        <translation>Untergrenze (N)</translation>
    </message>
    <message>
        <source>Upper (N)</source>
        <translation>Obergrenze (N)</translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation>Zyklen</translation>
    </message>
    <message>
        <source>Personas</source>
        <translation>Personas</translation>
    </message>
    <message>
        <source>k = %1, mean silhouette %2.</source>
        <translation>k = %1, mittlere Silhouette %2.</translation>
    </message>
    <message>
        <source>Persona</source>
        <translation>Persona</translation>
    </message>
    <message>
        <source>Vehicle ids</source>
        <translation>Fahrzeug-IDs</translation>
    </message>
    <message>
        <source>The vehicles on %1 and %2 by persona, the centres marked</source>
        <translation>Die Fahrzeuge über %1 und %2 nach Persona, die Zentren markiert</translation>
    </message>
    <message>
        <source>Skipped inputs</source>
        <translation>Übersprungene Eingaben</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>ImpactClassNames</name>
    <message>
        <source>Service load</source>
        <translation>Betriebslast</translation>
    </message>
    <message>
        <source>Mild event</source>
        <translation>Leichtes Ereignis</translation>
    </message>
    <message>
        <source>Severe event</source>
        <translation>Schweres Ereignis</translation>
    </message>
    <message>
        <source>service</source>
        <translation>Betrieb</translation>
    </message>
    <message>
        <source>mild</source>
        <translation>leicht</translation>
    </message>
    <message>
        <source>severe</source>
        <translation>schwer</translation>
    </message>
    <message>
        <source>Service loads</source>
        <translation>Betriebslasten</translation>
    </message>
    <message>
        <source>Mild special events</source>
        <translation>Leichte Sonderereignisse</translation>
    </message>
    <message>
        <source>Severe special events</source>
        <translation>Schwere Sonderereignisse</translation>
    </message>
    <message>
        <source>#1 Logistic regression</source>
        <translation>#1 Logistische Regression</translation>
    </message>
    <message>
        <source>#2 Decision tree</source>
        <translation>#2 Entscheidungsbaum</translation>
    </message>
    <message>
        <source>#3 Linear discriminant</source>
        <translation>#3 Lineare Diskriminanzanalyse</translation>
    </message>
    <message>
        <source>#4 Quadratic discriminant</source>
        <translation>#4 Quadratische Diskriminanzanalyse</translation>
    </message>
    <message>
        <source>#5 Naive Bayes</source>
        <translation>#5 Naiver Bayes</translation>
    </message>
    <message>
        <source>#6 SVM (linear)</source>
        <translation>#6 SVM (linear)</translation>
    </message>
    <message>
        <source>#7 k nearest neighbours</source>
        <translation>#7 k nächste Nachbarn</translation>
    </message>
    <message>
        <source>#8 SVM (quadratic)</source>
        <translation>#8 SVM (quadratisch)</translation>
    </message>
    <message>
        <source>#9 SVM (Gaussian)</source>
        <translation>#9 SVM (Gauß)</translation>
    </message>
</context>
<context>
    <name>PlotLayout</name>
    <message>
        <source>&quot;%1&quot;: missing; this is not a plot layout</source>
        <translation>„%1“ fehlt; dies ist kein Diagrammlayout</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unknown layout schema &quot;%2&quot; (expected &quot;%3&quot;)</source>
        <translation>„%1“: unbekanntes Layout-Schema „%2“ (erwartet „%3“)</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected &quot;time&quot; or &quot;distance&quot;</source>
        <translation>„%1“: „time“ oder „distance“ erwartet</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an array of plots</source>
        <translation>„%1“: Liste von Diagrammen erwartet</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an object</source>
        <translation>„%1“: Objekt erwartet</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an array of channel names</source>
        <translation>„%1“: Liste von Kanalnamen erwartet</translation>
    </message>
    <message>
        <source>&quot;%1[%2]&quot;: expected a channel name</source>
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
    <name>RideReport</name>
    <message>
        <source>%1 curves; curviness %2 rad per km (eq. 3.7).</source>
        <translation>%1 Kurven; Kurvigkeit %2 rad pro km (Gl. 3.7).</translation>
    </message>
    <message>
        <source>%1 special events.</source>
        <translation>%1 Sonderereignisse.</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Channels of the file</source>
        <translation>Kanäle der Datei</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <source>Converged</source>
        <translation>Konvergiert</translation>
    </message>
    <message>
        <source>Curve map (Figures 3.10, 3.11)</source>
        <translation>Kurvenkarte (Abbildungen 3.10, 3.11)</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>Kurven</translation>
    </message>
    <message>
        <source>Curviness (rad)</source>
        <translation>Kurvigkeit (rad)</translation>
    </message>
    <message>
        <source>Distance (km)</source>
        <translation>Strecke (km)</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Elevation gain h_p (eq. 3.8)</source>
        <translation>Höhengewinn h_p (Gl. 3.8)</translation>
    </message>
    <message>
        <source>Elevation loss h_n (eq. 3.9)</source>
        <translation>Höhenverlust h_n (Gl. 3.9)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>Ende (s)</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>GPS track</source>
        <translation>GPS-Spur</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>Inputs and software</source>
        <translation>Eingaben und Software</translation>
    </message>
    <message>
        <source>Mass and slope</source>
        <translation>Masse und Steigung</translation>
    </message>
    <message>
        <source>Mass convergence (Figure 2.11)</source>
        <translation>Konvergenz der Masse (Abbildung 2.11)</translation>
    </message>
    <message>
        <source>Mass estimate (section 2.3.3)</source>
        <translation>Geschätzte Masse (Abschnitt 2.3.3)</translation>
    </message>
    <message>
        <source>Mean radius (m)</source>
        <translation>Mittlerer Radius (m)</translation>
    </message>
    <message>
        <source>Mean speed</source>
        <translation>Mittlere Geschwindigkeit</translation>
    </message>
    <message>
        <source>Pseudo-damage of eq. 2.56 with the exponent β = %1.</source>
        <translation>Pseudoschädigung nach Gl. 2.56 mit dem Exponenten β = %1.</translation>
    </message>
    <message>
        <source>Pseudo-damage</source>
        <translation>Pseudoschädigung</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Rainflow matrices of %1 (Figure 2.15)</source>
        <translation>Rainflow-Matrizen von %1 (Abbildung 2.15)</translation>
    </message>
    <message>
        <source>Ride report: %1</source>
        <translation>Fahrtbericht: %1</translation>
    </message>
    <message>
        <source>Ride</source>
        <translation>Fahrt</translation>
    </message>
    <message>
        <source>Road roughness (ISO 8608)</source>
        <translation>Fahrbahnunebenheit (ISO 8608)</translation>
    </message>
    <message>
        <source>Road slope and elevation (Figures 2.9, 2.10)</source>
        <translation>Fahrbahnsteigung und Höhe (Abbildungen 2.9, 2.10)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <source>Share (%)</source>
        <translation>Anteil (%)</translation>
    </message>
    <message>
        <source>Special events</source>
        <translation>Sonderereignisse</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Beginn (s)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Time of valid acceleration events</source>
        <translation>Dauer gültiger Beschleunigungsereignisse</translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation>Abstimmung</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Vehicle and tuning</source>
        <translation>Fahrzeug und Abstimmung</translation>
    </message>
    <message>
        <source>Vehicle parameter</source>
        <translation>Fahrzeugparameter</translation>
    </message>
    <message>
        <source>Wheel forces and pseudo-damage</source>
        <translation>Radkräfte und Pseudoschädigung</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>x1 (α, z-score)</source>
        <translation>x1 (α, z-Wert)</translation>
    </message>
    <message>
        <source>x2 (ṡ, z-score)</source>
        <translation>x2 (ṡ, z-Wert)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
</context>
<context>
    <name>RoadWindows</name>
    <message>
        <source>a signal is missing</source>
        <translation>ein Signal fehlt</translation>
    </message>
    <message>
        <source>speed below %1 m/s</source>
        <translation>Geschwindigkeit unter %1 m/s</translation>
    </message>
    <message>
        <source>cornering: yaw rate above %1 rad/s</source>
        <translation>Kurvenfahrt: Gierrate über %1 rad/s</translation>
    </message>
    <message>
        <source>accelerating or braking harder than %1 m/s²</source>
        <translation>Beschleunigen oder Bremsen stärker als %1 m/s²</translation>
    </message>
    <message>
        <source>no octave band reached</source>
        <translation>kein Oktavband erreicht</translation>
    </message>
    <message>
        <source>unknown: estimator off</source>
        <translation>unbekannt: Schätzer aus</translation>
    </message>
    <message>
        <source>unknown: %1</source>
        <translation>unbekannt: %1</translation>
    </message>
    <message>
        <source>class %1 (confidence %2), %3 km/h</source>
        <translation>Klasse %1 (Konfidenz %2), %3 km/h</translation>
    </message>
</context>
<context>
    <name>ridescope::AnalyzeTask</name>
    <message>
        <source>Analysing %1</source>
        <translation>%1 wird ausgewertet</translation>
    </message>
    <message>
        <source>nothing could be estimated</source>
        <translation>nichts konnte geschätzt werden</translation>
    </message>
</context>
<context>
    <name>ridescope::AttachGpsTask</name>
    <message>
        <source>Attaching %1</source>
        <translation>%1 wird angehängt</translation>
    </message>
</context>
<context>
    <name>ridescope::BodeView</name>
    <message>
        <source>follow the cursor</source>
        <translation>dem Cursor folgen</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source>The speed is the mean speed of the road roughness window under the plots&apos; cursor</source>
        <translation>Die Geschwindigkeit ist die mittlere Geschwindigkeit des Rauheitsfensters unter dem Cursor der Diagramme</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Magnitude [–]</source>
        <translation>Betrag [–]</translation>
    </message>
    <message>
        <source>Phase [°]</source>
        <translation>Phase [°]</translation>
    </message>
    <message>
        <source>Frequency [Hz]</source>
        <translation>Frequenz [Hz]</translation>
    </message>
    <message>
        <source>H_ft: front wheel travel</source>
        <translation>H_ft: Radweg vorn</translation>
    </message>
    <message>
        <source>H_rr: rear wheel travel</source>
        <translation>H_rr: Radweg hinten</translation>
    </message>
    <message>
        <source>z_s: sprung mass at the COG</source>
        <translation>z_s: gefederte Masse im Schwerpunkt</translation>
    </message>
    <message>
        <source>The vehicle %1 was analysed with</source>
        <translation>Das Fahrzeug, mit dem %1 ausgewertet wurde</translation>
    </message>
    <message>
        <source>The reference vehicle: no analysed ride is shown</source>
        <translation>Das Referenzfahrzeug: keine ausgewertete Fahrt wird angezeigt</translation>
    </message>
    <message>
        <source>No vehicle to draw the transfer functions of: %1</source>
        <translation>Kein Fahrzeug für die Übertragungsfunktionen: %1</translation>
    </message>
    <message>
        <source>%1: sprung mass %2 kg, wheelbase p = %3 m</source>
        <translation>%1: gefederte Masse %2 kg, Radstand p = %3 m</translation>
    </message>
    <message>
        <source>, rear delay τ = p / v = %1 s</source>
        <translation>, Verzögerung hinten τ = p / v = %1 s</translation>
    </message>
    <message>
        <source>bounce</source>
        <translation>Huben</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>front wheel hop</source>
        <translation>Radspringen vorn</translation>
    </message>
    <message>
        <source>rear wheel hop</source>
        <translation>Radspringen hinten</translation>
    </message>
    <message>
        <source>%1 %2 Hz</source>
        <translation>%1 %2 Hz</translation>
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
            <numerusform>%n Messwert</numerusform>
            <numerusform>%n Messwerte</numerusform>
        </translation>
    </message>
    <message>
        <source>Estimated force parts</source>
        <translation>Geschätzte Kraftanteile</translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelMapController</name>
    <message>
        <source>Channels are mapped on a ride as it was loaded; map them there and estimate again.</source>
        <translation>Kanäle werden auf einer Fahrt zugeordnet, wie sie geladen wurde; dort zuordnen und erneut schätzen.</translation>
    </message>
    <message>
        <source>The channel map could not be saved: %1</source>
        <translation>Die Kanalzuordnung konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>The ride was closed.</source>
        <translation>Die Fahrt wurde geschlossen.</translation>
    </message>
    <message>
        <source>Mapping the channels of %1</source>
        <translation>Kanäle von %1 werden zugeordnet</translation>
    </message>
    <message>
        <source>%1 (channel map of logger %2, saved)</source>
        <translation>%1 (Kanalzuordnung des Loggers %2, gespeichert)</translation>
    </message>
    <message>
        <source>The channel map of logger %1 was not applied: %2</source>
        <translation>Die Kanalzuordnung des Loggers %1 wurde nicht angewendet: %2</translation>
    </message>
    <message>
        <source>%1 (channel map of logger %2)</source>
        <translation>%1 (Kanalzuordnung des Loggers %2)</translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelMapDialog</name>
    <message>
        <source>Map channels of %1</source>
        <translation>Kanäle von %1 zuordnen</translation>
    </message>
    <message>
        <source>Choose the canonical channel each of the logger&apos;s channels stands for, and the unit it is in (or a factor and an offset: value · factor + offset). The map is saved for the logger: its next files open mapped.</source>
        <translation>Wählen Sie für jeden Kanal des Loggers den kanonischen Kanal, für den er steht, und seine Einheit (oder Faktor und Offset: Wert · Faktor + Offset). Die Zuordnung wird für den Logger gespeichert: seine nächsten Dateien öffnen zugeordnet.</translation>
    </message>
    <message>
        <source>The name the map is saved under; any file whose channels it names opens with it</source>
        <translation>Der Name, unter dem die Zuordnung gespeichert wird; jede Datei, deren Kanäle sie nennt, öffnet mit ihr</translation>
    </message>
    <message>
        <source>&amp;Logger:</source>
        <translation>&amp;Logger:</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <source>File unit</source>
        <translation>Einheit der Datei</translation>
    </message>
    <message>
        <source>First values</source>
        <translation>Erste Werte</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Factor</source>
        <translation>Faktor</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Offset</translation>
    </message>
    <message>
        <source>First value mapped</source>
        <translation>Erster Wert zugeordnet</translation>
    </message>
    <message>
        <source>(as it is)</source>
        <translation>(unverändert)</translation>
    </message>
    <message>
        <source>The channel stays as the file has it, an extra channel</source>
        <translation>Der Kanal bleibt, wie die Datei ihn hat, ein zusätzlicher Kanal</translation>
    </message>
    <message>
        <source>%1, in %2</source>
        <translation>%1, in %2</translation>
    </message>
    <message>
        <source>factor, offset</source>
        <translation>Faktor, Offset</translation>
    </message>
    <message>
        <source>The unit the file&apos;s values are in, converted to the target&apos;s unit; empty: the factor and offset apply</source>
        <translation>Die Einheit der Werte in der Datei, umgerechnet in die Einheit des Ziels; leer: Faktor und Offset gelten</translation>
    </message>
    <message>
        <source>value · factor + offset, in the target&apos;s unit</source>
        <translation>Wert · Faktor + Offset, in der Einheit des Ziels</translation>
    </message>
    <message>
        <source>Row %1 (%2): %3</source>
        <translation>Zeile %1 (%2): %3</translation>
    </message>
    <message>
        <source>not valid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <source>Choose a target for at least one channel.</source>
        <translation>Wählen Sie für mindestens einen Kanal ein Ziel.</translation>
    </message>
    <message>
        <source>Give the logger a name: the map is saved under it.</source>
        <translation>Geben Sie dem Logger einen Namen: die Zuordnung wird darunter gespeichert.</translation>
    </message>
</context>
<context>
    <name>ridescope::CompareRidesDialog</name>
    <message>
        <source>Compare rides</source>
        <translation>Fahrten vergleichen</translation>
    </message>
    <message>
        <source>Ride</source>
        <translation>Fahrt</translation>
    </message>
    <message>
        <source>Time offset [s]</source>
        <translation>Zeitversatz [s]</translation>
    </message>
    <message>
        <source>Distance offset [m]</source>
        <translation>Streckenversatz [m]</translation>
    </message>
    <message>
        <source>&amp;Mark the cursor</source>
        <translation>Cursor &amp;markieren</translation>
    </message>
    <message>
        <source>Remembers where the cursor is: the event the other rides are aligned on</source>
        <translation>Merkt sich die Cursorposition: das Ereignis, an dem die anderen Fahrten ausgerichtet werden</translation>
    </message>
    <message>
        <source>Each ride is drawn shifted by its offset along the x-axis; what is read off its traces is read at its own time.</source>
        <translation>Jede Fahrt wird um ihren Versatz entlang der x-Achse verschoben gezeichnet; was an ihren Verläufen abgelesen wird, gilt zu ihrer eigenen Zeit.</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Align at cursor</source>
        <translation>Am Cursor ausrichten</translation>
    </message>
    <message>
        <source>Moves this ride so that its point under the cursor lies on the mark</source>
        <translation>Verschiebt diese Fahrt so, dass ihr Punkt unter dem Cursor auf der Markierung liegt</translation>
    </message>
    <message>
        <source>Place the cursor on the event first.</source>
        <translation>Setzen Sie zuerst den Cursor auf das Ereignis.</translation>
    </message>
    <message>
        <source>Mark at %1 m</source>
        <translation>Markierung bei %1 m</translation>
    </message>
    <message>
        <source>Mark at %1 s</source>
        <translation>Markierung bei %1 s</translation>
    </message>
</context>
<context>
    <name>ridescope::CurveMapView</name>
    <message>
        <source>GPS track</source>
        <translation>GPS-Spur</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>N</source>
        <comment>north</comment>
        <translation>N</translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation>Einfärben nach:</translation>
    </message>
    <message>
        <source>East [m]</source>
        <translation>Ost [m]</translation>
    </message>
    <message>
        <source>North [m]</source>
        <translation>Nord [m]</translation>
    </message>
    <message>
        <source>Curve detection</source>
        <translation>Kurvenerkennung</translation>
    </message>
    <message>
        <source>Selected window</source>
        <translation>Gewähltes Fenster</translation>
    </message>
    <message>
        <source>Classification result (r̄_c, γ̄)</source>
        <translation>Klassifikationsergebnis (r̄_c, γ̄)</translation>
    </message>
    <message>
        <source>Circle fitted to the GPS track</source>
        <translation>An die GPS-Spur angepasster Kreis</translation>
    </message>
    <message>
        <source>Cursor</source>
        <translation>Cursor</translation>
    </message>
    <message>
        <source>No.</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>Beginn [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>Ende [s]</translation>
    </message>
    <message>
        <source>v̄ [km/h]</source>
        <translation>v̄ [km/h]</translation>
    </message>
    <message>
        <source>φ̄ [°]</source>
        <translation>φ̄ [°]</translation>
    </message>
    <message>
        <source>r̄_c [m]</source>
        <translation>r̄_c [m]</translation>
    </message>
    <message>
        <source>γ̄ [°]</source>
        <translation>γ̄ [°]</translation>
    </message>
    <message>
        <source>c [rad]</source>
        <translation>c [rad]</translation>
    </message>
    <message>
        <source>Mean roll angle and the side the curve turns to</source>
        <translation>Mittlerer Rollwinkel und die Seite, zu der die Kurve dreht</translation>
    </message>
    <message>
        <source>Curviness c = ∫ κ dx over the curve (eq. 3.5)</source>
        <translation>Kurvigkeit c = ∫ κ dx über die Kurve (Gl. 3.5)</translation>
    </message>
    <message>
        <source>Open a ride to see its GPS track.</source>
        <translation>Öffnen Sie eine Fahrt, um ihre GPS-Spur zu sehen.</translation>
    </message>
    <message>
        <source>This ride has no GPS track (lat, lon)</source>
        <translation>Diese Fahrt hat keine GPS-Spur (lat, lon)</translation>
    </message>
    <message>
        <source>Curvature 1/r̄_c of the curves</source>
        <translation>Krümmung 1/r̄_c der Kurven</translation>
    </message>
    <message>
        <source>Curviness c of the curves</source>
        <translation>Kurvigkeit c der Kurven</translation>
    </message>
    <message>
        <source>Road curviness C per km</source>
        <translation>Straßenkurvigkeit C je km</translation>
    </message>
    <message>
        <source>ISO 8608 road class</source>
        <translation>Straßenklasse nach ISO 8608</translation>
    </message>
    <message>
        <source>Slope (estimated)</source>
        <translation>Steigung (geschätzt)</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Estimate the customer loads of the ride (Ride menu) to detect its curves.</source>
        <translation>Schätzen Sie die Kundenlasten der Fahrt (Menü Fahrt), um ihre Kurven zu erkennen.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>%1 m … %2 m of the ride</source>
        <translation>%1 m … %2 m der Fahrt</translation>
    </message>
    <message>
        <source>Curvature 1/r̄_c [1/km]</source>
        <translation>Krümmung 1/r̄_c [1/km]</translation>
    </message>
    <message>
        <source>Curviness c [rad]</source>
        <translation>Kurvigkeit c [rad]</translation>
    </message>
    <message>
        <source>%1: C = %2</source>
        <translation>%1: C = %2</translation>
    </message>
    <message>
        <source>Road curviness C per %1 km [rad]</source>
        <translation>Straßenkurvigkeit C je %1 km [rad]</translation>
    </message>
    <message>
        <source>ISO 8608 road class (grey: unknown)</source>
        <translation>Straßenklasse nach ISO 8608 (grau: unbekannt)</translation>
    </message>
    <message>
        <source>Slope [%]</source>
        <translation>Steigung [%]</translation>
    </message>
    <message>
        <source>Speed [km/h]</source>
        <translation>Geschwindigkeit [km/h]</translation>
    </message>
    <message>
        <source>Curve %1 (%2)
r̄_c = %3 m   γ̄ = %4°   c = %5 rad</source>
        <translation>Kurve %1 (%2)
r̄_c = %3 m   γ̄ = %4°   c = %5 rad</translation>
    </message>
    <message>
        <source>
Circle fitted to the GPS track: r = %1 m</source>
        <translation>
An die GPS-Spur angepasster Kreis: r = %1 m</translation>
    </message>
</context>
<context>
    <name>ridescope::DecisionSurfaceView</name>
    <message>
        <source>x1 (angular wheel acceleration, standardised)</source>
        <translation>x1 (Radwinkelbeschleunigung, standardisiert)</translation>
    </message>
    <message>
        <source>x2 (suspension travel velocity, standardised)</source>
        <translation>x2 (Federweggeschwindigkeit, standardisiert)</translation>
    </message>
    <message>
        <source>Misclassified (cross-validation)</source>
        <translation>Falsch klassifiziert (Kreuzvalidierung)</translation>
    </message>
    <message>
        <source>x1</source>
        <translation>x1</translation>
    </message>
    <message>
        <source>x2</source>
        <translation>x2</translation>
    </message>
</context>
<context>
    <name>ridescope::EstimatorView</name>
    <message>
        <source>Distance [m]</source>
        <translation>Strecke [m]</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
</context>
<context>
    <name>ridescope::FeatureHistogramView</name>
    <message>
        <source>Vehicles</source>
        <translation>Fahrzeuge</translation>
    </message>
    <message>
        <source>vehicles</source>
        <translation>Fahrzeuge</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>95 % intervals</source>
        <translation>95-%-Intervalle</translation>
    </message>
</context>
<context>
    <name>ridescope::FleetDatabaseDialog</name>
    <message>
        <source>Open fleet database</source>
        <translation>Flottendatenbank öffnen</translation>
    </message>
    <message>
        <source>postgresql://USER@HOST:PORT/DBNAME or sqlite:PATH</source>
        <translation>postgresql://BENUTZER@HOST:PORT/DATENBANK oder sqlite:PFAD</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keines</translation>
    </message>
    <message>
        <source>Store URL:</source>
        <translation>URL des Speichers:</translation>
    </message>
    <message>
        <source>Password:</source>
        <translation>Passwort:</translation>
    </message>
</context>
<context>
    <name>ridescope::FleetWindow</name>
    <message>
        <source>Fleet</source>
        <translation>Flotte</translation>
    </message>
    <message>
        <source>Feature:</source>
        <translation>Merkmal:</translation>
    </message>
    <message>
        <source>Quantiles</source>
        <translation>Quantile</translation>
    </message>
    <message>
        <source>Grouped by:</source>
        <translation>Gruppiert nach:</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Gruppen</translation>
    </message>
    <message>
        <source>x:</source>
        <translation>x:</translation>
    </message>
    <message>
        <source>y:</source>
        <translation>y:</translation>
    </message>
    <message>
        <source>Personas</source>
        <translation>Personas</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1: kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: not JSON: %2</source>
        <translation>%1: kein JSON: %2</translation>
    </message>
    <message>
        <source>%1: schema: expected %2</source>
        <translation>%1: schema: %2 erwartet</translation>
    </message>
    <message>
        <source>%1: store: only a SQLite store can be opened here, not &apos;%2&apos;</source>
        <translation>%1: store: hier lässt sich nur ein SQLite-Speicher öffnen, nicht „%2“</translation>
    </message>
    <message>
        <source>%1: store: %2 does not exist</source>
        <translation>%1: store: %2 existiert nicht</translation>
    </message>
    <message>
        <source>Fleet: %1</source>
        <translation>Flotte: %1</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <source>Filter the vehicles (id or any value)</source>
        <translation>Fahrzeuge filtern (Kennung oder ein Wert)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Export &amp;figure</source>
        <translation>&amp;Abbildung exportieren</translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>%1: no such figure (quantiles, groups, personas)</source>
        <translation>%1: keine solche Abbildung (quantiles, groups, personas)</translation>
    </message>
    <message>
        <source>Open fleet &amp;database…</source>
        <translation>Flotten&amp;datenbank öffnen…</translation>
    </message>
    <message>
        <source>The vehicles of every profile of a fleet store, SQLite or PostgreSQL, read without writing to it</source>
        <translation>Die Fahrzeuge aller Profile eines Flottenspeichers, SQLite oder PostgreSQL, gelesen, ohne in ihn zu schreiben</translation>
    </message>
    <message>
        <source>Cannot open the fleet store</source>
        <translation>Der Flottenspeicher kann nicht geöffnet werden</translation>
    </message>
</context>
<context>
    <name>ridescope::GpsAttachController</name>
    <message>
        <source>A GPS track is attached to a ride as it was loaded; attach it there and estimate again.</source>
        <translation>Eine GPS-Spur wird an eine Fahrt so angehängt, wie sie geladen wurde; hängen Sie sie dort an und schätzen Sie erneut.</translation>
    </message>
    <message>
        <source>The ride was closed.</source>
        <translation>Die Fahrt wurde geschlossen.</translation>
    </message>
    <message>
        <source>%1 attached: %2 fixes at an offset of %3 s</source>
        <translation>%1 angehängt: %2 Positionen mit einem Versatz von %3 s</translation>
    </message>
    <message>
        <source>The track and the ride do not both carry absolute time.</source>
        <translation>Spur und Fahrt tragen nicht beide absolute Zeit.</translation>
    </message>
</context>
<context>
    <name>ridescope::GpsOffsetDialog</name>
    <message>
        <source>Attach GPS track</source>
        <translation>GPS-Spur anhängen</translation>
    </message>
    <message>
        <source>%1: %2 fixes from %3</source>
        <translation>%1: %2 Positionen ab %3</translation>
    </message>
    <message>
        <source>The ride and the track both carry UTC times: an offset of 0 s aligns them; another offset corrects a clock that is off.</source>
        <translation>Fahrt und Spur tragen beide UTC-Zeiten: Ein Versatz von 0 s richtet sie aneinander aus; ein anderer Versatz korrigiert eine falsch gehende Uhr.</translation>
    </message>
    <message>
        <source>The ride carries no absolute time: the offset is the ride time of the track&apos;s first fix.</source>
        <translation>Die Fahrt trägt keine absolute Zeit: Der Versatz ist die Fahrtzeit der ersten Position der Spur.</translation>
    </message>
    <message>
        <source>Matching the GPS speed to the ride&apos;s speed suggests %1 s (r = %2, rms %3 m/s over %4 s).</source>
        <translation>Der Abgleich der GPS-Geschwindigkeit mit der Geschwindigkeit der Fahrt schlägt %1 s vor (r = %2, RMS %3 m/s über %4 s).</translation>
    </message>
    <message>
        <source>The GPS speed could not be matched to the ride&apos;s speed (no speed channel v, or too little overlap).</source>
        <translation>Die GPS-Geschwindigkeit ließ sich nicht mit der Geschwindigkeit der Fahrt abgleichen (kein Geschwindigkeitskanal v oder zu wenig Überlappung).</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Offset:</source>
        <translation>Versatz:</translation>
    </message>
    <message>
        <source>Use the suggested offset</source>
        <translation>Vorgeschlagenen Versatz übernehmen</translation>
    </message>
</context>
<context>
    <name>ridescope::GroupBoxView</name>
    <message>
        <source>%1 (n = %2)</source>
        <translation>%1 (n = %2)</translation>
    </message>
</context>
<context>
    <name>ridescope::HillinessView</name>
    <message>
        <source>Elevation [m]</source>
        <translation>Höhe [m]</translation>
    </message>
    <message>
        <source>H per km [m]</source>
        <translation>H je km [m]</translation>
    </message>
    <message>
        <source>uphill hₚ, Hₚ</source>
        <translation>bergauf hₚ, Hₚ</translation>
    </message>
    <message>
        <source>downhill hₙ, Hₙ</source>
        <translation>bergab hₙ, Hₙ</translation>
    </message>
    <message>
        <source>Δh = hₚ + hₙ</source>
        <translation>Δh = hₚ + hₙ</translation>
    </message>
    <message>
        <source>GPS altitude</source>
        <translation>GPS-Höhe</translation>
    </message>
    <message>
        <source>from true slope</source>
        <translation>aus wahrer Steigung</translation>
    </message>
    <message>
        <source>Distance [km]</source>
        <translation>Strecke [km]</translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see how hilly its roads are</source>
        <translation>Kundenlasten einer Fahrt schätzen (Menü Fahrt), um zu sehen, wie hügelig ihre Straßen sind</translation>
    </message>
    <message>
        <source>The hilliness is counted over the distance travelled: the ride needs the speed channel &apos;v&apos;</source>
        <translation>Die Hügeligkeit wird über die gefahrene Strecke gezählt: Die Fahrt braucht den Geschwindigkeitskanal &apos;v&apos;</translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingCandidateModel</name>
    <message>
        <source>%1 by %2 at %3</source>
        <translation>%1 von %2 am %3</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>A label away from every candidate window</source>
        <translation>Ein Label abseits aller Kandidatenfenster</translation>
    </message>
    <message>
        <source>Above the service-load threshold and flagged by the model</source>
        <translation>Über der Betriebslastschwelle und vom Modell markiert</translation>
    </message>
    <message>
        <source>Flagged by the model</source>
        <translation>Vom Modell markiert</translation>
    </message>
    <message>
        <source>Above the service-load threshold</source>
        <translation>Über der Betriebslastschwelle</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Label</translation>
    </message>
    <message>
        <source>x1</source>
        <translation>x1</translation>
    </message>
    <message>
        <source>x2</source>
        <translation>x2</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <source>Standardised peak-to-peak angular wheel acceleration (eq. 4.8)</source>
        <translation>Standardisierter Spitze-Spitze-Wert der Radwinkelbeschleunigung (Gl. 4.8)</translation>
    </message>
    <message>
        <source>Standardised peak-to-peak suspension travel velocity (eq. 4.8)</source>
        <translation>Standardisierter Spitze-Spitze-Wert der Federweggeschwindigkeit (Gl. 4.8)</translation>
    </message>
    <message>
        <source>The class the current model predicts</source>
        <translation>Die Klasse, die das aktuelle Modell vorhersagt</translation>
    </message>
    <message>
        <source>The model&apos;s score of its class minus the next best</source>
        <translation>Bewertung des Modells für seine Klasse abzüglich der nächstbesten</translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingController</name>
    <message>
        <source>bundled model</source>
        <translation>mitgeliefertes Modell</translation>
    </message>
    <message>
        <source>Not read: %1</source>
        <translation>Nicht gelesen: %1</translation>
    </message>
    <message>
        <source>no labels file: choose one with Save labels as…</source>
        <translation>keine Labeldatei: wählen Sie eine mit „Labels speichern unter…“</translation>
    </message>
    <message>
        <source>No analysed ride is open to detect its special events again</source>
        <translation>Keine analysierte Fahrt ist geöffnet, deren Sonderereignisse neu erkannt werden könnten</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>Wird gespeichert…</translation>
    </message>
    <message>
        <source>Saved: %1 of %2</source>
        <translation>Gespeichert: %1 zu %2</translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n Label</numerusform>
            <numerusform>%n Labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n ride(s)</source>
        <translation>
            <numerusform>%n Fahrt</numerusform>
            <numerusform>%n Fahrten</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 was not opened from a file: only a ride file can be labelled (its labels name the file and its sha256).</source>
        <translation>%1 wurde nicht aus einer Datei geöffnet: Labels gibt es nur für Fahrtdateien (sie nennen die Datei und ihren SHA-256).</translation>
    </message>
    <message numerus="yes">
        <source>%1 has changed since it was labelled (its sha256 is now %2…, the labels are of %3…). Its %n label(s) are shown read-only and are not attached to the changed file.</source>
        <translation>
            <numerusform>%1 hat sich geändert, seit sie gelabelt wurde (ihr SHA-256 ist jetzt %2…, die Labels gehören zu %3…). Ihr %n Label wird schreibgeschützt gezeigt und nicht an die geänderte Datei gehängt.</numerusform>
            <numerusform>%1 hat sich geändert, seit sie gelabelt wurde (ihr SHA-256 ist jetzt %2…, die Labels gehören zu %3…). Ihre %n Labels werden schreibgeschützt gezeigt und nicht an die geänderte Datei gehängt.</numerusform>
        </translation>
    </message>
    <message>
        <source>No candidates: %1</source>
        <translation>Keine Kandidaten: %1</translation>
    </message>
    <message>
        <source>%1 candidates, %2 labelled</source>
        <translation>%1 Kandidaten, %2 gelabelt</translation>
    </message>
    <message>
        <source>This ride&apos;s labels are read-only</source>
        <translation>Die Labels dieser Fahrt sind schreibgeschützt</translation>
    </message>
    <message>
        <source>Select a candidate or place the cursor on the plots first</source>
        <translation>Wählen Sie zuerst einen Kandidaten oder setzen Sie den Cursor in die Diagramme</translation>
    </message>
    <message>
        <source>Relabel %1 s as %2</source>
        <translation>%1 s neu als %2 labeln</translation>
    </message>
    <message>
        <source>Label %1 s as %2</source>
        <translation>%1 s als %2 labeln</translation>
    </message>
    <message>
        <source>Remove the label at %1 s</source>
        <translation>Label bei %1 s entfernen</translation>
    </message>
    <message>
        <source>Changed a label of %1</source>
        <translation>Ein Label von %1 geändert</translation>
    </message>
    <message>
        <source>Service load</source>
        <translation>Betriebslast</translation>
    </message>
    <message>
        <source>Label the selected window a service load (0)</source>
        <translation>Gewähltes Fenster als Betriebslast labeln (0)</translation>
    </message>
    <message>
        <source>Mild</source>
        <translation>Leicht</translation>
    </message>
    <message>
        <source>Label the selected window a mild special event (1)</source>
        <translation>Gewähltes Fenster als leichtes Sonderereignis labeln (1)</translation>
    </message>
    <message>
        <source>Severe</source>
        <translation>Schwer</translation>
    </message>
    <message>
        <source>Label the selected window a severe special event (2)</source>
        <translation>Gewähltes Fenster als schweres Sonderereignis labeln (2)</translation>
    </message>
    <message>
        <source>Remove label</source>
        <translation>Label entfernen</translation>
    </message>
    <message>
        <source>Remove the label of the selected window (Delete)</source>
        <translation>Label des gewählten Fensters entfernen (Entf)</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Nächster</translation>
    </message>
    <message>
        <source>The next candidate (N)</source>
        <translation>Der nächste Kandidat (N)</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>Vorheriger</translation>
    </message>
    <message>
        <source>The previous candidate (P)</source>
        <translation>Der vorherige Kandidat (P)</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Undo: %1 (Ctrl+Z)</source>
        <translation>Rückgängig: %1 (Strg+Z)</translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation>Nichts rückgängig zu machen</translation>
    </message>
    <message>
        <source>Redo: %1 (Ctrl+Shift+Z)</source>
        <translation>Wiederholen: %1 (Strg+Umschalt+Z)</translation>
    </message>
    <message>
        <source>Nothing to redo</source>
        <translation>Nichts zu wiederholen</translation>
    </message>
    <message>
        <source>&amp;Open labels…</source>
        <translation>Labels ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Save labels &amp;as…</source>
        <translation>Labels speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Use impact &amp;model…</source>
        <translation>Stoß&amp;modell verwenden…</translation>
    </message>
    <message>
        <source>Classify the candidates with a saved impact model</source>
        <translation>Die Kandidaten mit einem gespeicherten Stoßmodell klassifizieren</translation>
    </message>
    <message>
        <source>&amp;Train classifier…</source>
        <translation>Klassifikator &amp;trainieren…</translation>
    </message>
    <message>
        <source>Cross-validate and train an impact classifier on the labels (Ctrl+T)</source>
        <translation>Einen Stoßklassifikator an den Labels kreuzvalidieren und trainieren (Strg+T)</translation>
    </message>
    <message>
        <source>Open labels</source>
        <translation>Labels öffnen</translation>
    </message>
    <message>
        <source>Labels (*.json);;All files (*)</source>
        <translation>Labels (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot open labels</source>
        <translation>Labels können nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Save labels as</source>
        <translation>Labels speichern unter</translation>
    </message>
    <message>
        <source>Labels (*.json)</source>
        <translation>Labels (*.json)</translation>
    </message>
    <message>
        <source>Cannot save labels</source>
        <translation>Labels können nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Use impact model</source>
        <translation>Stoßmodell verwenden</translation>
    </message>
    <message>
        <source>Impact models (*.json);;All files (*)</source>
        <translation>Stoßmodelle (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot use the model</source>
        <translation>Das Modell kann nicht verwendet werden</translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingDock</name>
    <message>
        <source>Label the changed file anew</source>
        <translation>Geänderte Datei neu labeln</translation>
    </message>
    <message>
        <source>Review queue</source>
        <translation>Prüfreihenfolge</translation>
    </message>
    <message>
        <source>Ride:</source>
        <translation>Fahrt:</translation>
    </message>
    <message>
        <source>Labels file:</source>
        <translation>Labeldatei:</translation>
    </message>
    <message>
        <source>your name or initials</source>
        <translation>Ihr Name oder Kürzel</translation>
    </message>
    <message>
        <source>Recorded with every label you set</source>
        <translation>Wird mit jedem Label gespeichert, das Sie setzen</translation>
    </message>
    <message>
        <source>Author:</source>
        <translation>Autor:</translation>
    </message>
    <message>
        <source>z ≥ </source>
        <translation>z ≥ </translation>
    </message>
    <message>
        <source>A window is a candidate when x1 or x2 reaches this many standard deviations, or when the model classifies it as a special event</source>
        <translation>Ein Fenster ist Kandidat, wenn x1 oder x2 so viele Standardabweichungen erreicht oder das Modell es als Sonderereignis klassifiziert</translation>
    </message>
    <message>
        <source>Candidates:</source>
        <translation>Kandidaten:</translation>
    </message>
    <message>
        <source>Windows not labelled yet first, those the model is least certain about first</source>
        <translation>Noch nicht gelabelte Fenster zuerst, darunter die, bei denen das Modell am unsichersten ist</translation>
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
        <source>%1 not opened: a CAN log needs its DBC file</source>
        <translation>%1 nicht geöffnet: eine CAN-Aufzeichnung braucht ihre DBC-Datei</translation>
    </message>
    <message>
        <source>CAN database for %1</source>
        <translation>CAN-Datenbank für %1</translation>
    </message>
    <message>
        <source>CAN databases (*.dbc);;All files (*)</source>
        <translation>CAN-Datenbanken (*.dbc);;Alle Dateien (*)</translation>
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
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>The language changes when ridescope starts next.</source>
        <translation>Die Sprache wechselt beim nächsten Start von ridescope.</translation>
    </message>
    <message>
        <source>&amp;New virtual ride…</source>
        <translation>&amp;Neue virtuelle Fahrt…</translation>
    </message>
    <message>
        <source>&amp;Ride</source>
        <translation>&amp;Fahrt</translation>
    </message>
    <message>
        <source>&amp;Estimate customer loads</source>
        <translation>Kundenlasten &amp;schätzen</translation>
    </message>
    <message>
        <source>Road slope, mass and wheel forces of the active ride (chapter 2), opened as a ride with its estimates</source>
        <translation>Fahrbahnsteigung, Masse und Radkräfte der aktiven Fahrt (Kapitel 2), geöffnet als Fahrt mit ihren Schätzwerten</translation>
    </message>
    <message>
        <source>Rainflow</source>
        <translation>Rainflow</translation>
    </message>
    <message>
        <source>Curve map</source>
        <translation>Kurvenkarte</translation>
    </message>
    <message>
        <source>Slope and elevation</source>
        <translation>Steigung und Höhe</translation>
    </message>
    <message>
        <source>Mass convergence</source>
        <translation>Massenkonvergenz</translation>
    </message>
    <message>
        <source>Road PSD and ISO class</source>
        <translation>Unebenheitsdichte und ISO-Klasse</translation>
    </message>
    <message>
        <source>Hilliness</source>
        <translation>Hügeligkeit</translation>
    </message>
    <message>
        <source>Transfer functions</source>
        <translation>Übertragungsfunktionen</translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>Labels</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>&amp;Labels</translation>
    </message>
    <message>
        <source>Attach &amp;GPS track…</source>
        <translation>&amp;GPS-Spur anhängen…</translation>
    </message>
    <message>
        <source>Attach GPS track</source>
        <translation>GPS-Spur anhängen</translation>
    </message>
    <message>
        <source>GPS tracks (%1);;All files (*)</source>
        <translation>GPS-Spuren (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Puts a GPX or NMEA track on the active ride&apos;s clock as its lat, lon and alt channels</source>
        <translation>Legt eine GPX- oder NMEA-Spur als ihre Kanäle lat, lon und alt auf die Uhr der aktiven Fahrt</translation>
    </message>
    <message>
        <source>Cannot attach GPS track</source>
        <translation>GPS-Spur kann nicht angehängt werden</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Export &amp;figure</source>
        <translation>&amp;Abbildung exportieren</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <source>Export &amp;report…</source>
        <translation>&amp;Bericht exportieren…</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>HTML report (*.html);;PDF report (*.pdf)</source>
        <translation>HTML-Bericht (*.html);;PDF-Bericht (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation>Bericht kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>The report of the active ride&apos;s analysis: profile, figures, vehicle, tuning and input hashes</source>
        <translation>Der Bericht zur Analyse der aktiven Fahrt: Profil, Abbildungen, Fahrzeug, Abstimmung und Prüfsummen der Eingaben</translation>
    </message>
    <message>
        <source>The active ride has no analysis yet: Ride → Estimate customer loads first.</source>
        <translation>Die aktive Fahrt ist noch nicht analysiert: zuerst Fahrt → Kundenlasten schätzen.</translation>
    </message>
    <message>
        <source>%1: a report is written as .html or .pdf</source>
        <translation>%1: ein Bericht wird als .html oder .pdf geschrieben</translation>
    </message>
    <message>
        <source>ride</source>
        <translation>Fahrt</translation>
    </message>
    <message>
        <source>vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <source>Cannot map channels</source>
        <translation>Kanäle können nicht zugeordnet werden</translation>
    </message>
    <message>
        <source>&amp;Map channels…</source>
        <translation>Kanäle &amp;zuordnen…</translation>
    </message>
    <message>
        <source>Renames and converts the logger&apos;s channels onto the canonical ones; the next file of the logger opens mapped</source>
        <translation>Benennt die Kanäle des Loggers in die kanonischen um und rechnet sie um; die nächste Datei des Loggers öffnet zugeordnet</translation>
    </message>
    <message>
        <source>&amp;Compare rides…</source>
        <translation>Fahrten &amp;vergleichen…</translation>
    </message>
    <message>
        <source>Draws each open ride shifted by a time or distance offset, to compare rides side by side</source>
        <translation>Zeichnet jede offene Fahrt um einen Zeit- oder Streckenversatz verschoben, um Fahrten nebeneinander zu vergleichen</translation>
    </message>
    <message>
        <source>&amp;Vehicle</source>
        <translation>Fahr&amp;zeug</translation>
    </message>
    <message>
        <source>Cannot open the workspace</source>
        <translation>Arbeitsbereich kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Open fl&amp;eet…</source>
        <translation>Fl&amp;otte öffnen…</translation>
    </message>
    <message>
        <source>Open fleet</source>
        <translation>Flotte öffnen</translation>
    </message>
    <message>
        <source>Fleet summary (*.json)</source>
        <translation>Flottenzusammenfassung (*.json)</translation>
    </message>
    <message>
        <source>Cannot open the fleet</source>
        <translation>Die Flotte lässt sich nicht öffnen</translation>
    </message>
    <message>
        <source>The fleet window of a fleet.json written by ridescope fleet, with the vehicles of its store</source>
        <translation>Das Flottenfenster einer von ridescope fleet geschriebenen fleet.json, mit den Fahrzeugen ihres Speichers</translation>
    </message>
    <message>
        <source>Open fleet &amp;database…</source>
        <translation>Flotten&amp;datenbank öffnen…</translation>
    </message>
    <message>
        <source>The fleet window of every profile of a fleet store, SQLite or PostgreSQL (the URL of ridescope fleet --db)</source>
        <translation>Das Flottenfenster aller Profile eines Flottenspeichers, SQLite oder PostgreSQL (die URL von ridescope fleet --db)</translation>
    </message>
</context>
<context>
    <name>ridescope::MassView</name>
    <message>
        <source>estimator paused</source>
        <translation>Schätzer pausiert</translation>
    </message>
    <message>
        <source>±5 % of true mass</source>
        <translation>±5 % der wahren Masse</translation>
    </message>
    <message>
        <source>true mass</source>
        <translation>wahre Masse</translation>
    </message>
    <message>
        <source>estimated mass</source>
        <translation>geschätzte Masse</translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see how its mass estimate converges</source>
        <translation>Kundenlasten einer Fahrt schätzen (Menü Fahrt), um zu sehen, wie ihre Massenschätzung konvergiert</translation>
    </message>
    <message>
        <source>converged after %1 min</source>
        <translation>konvergiert nach %1 min</translation>
    </message>
    <message>
        <source>Mass [kg]</source>
        <translation>Masse [kg]</translation>
    </message>
</context>
<context>
    <name>ridescope::PersonaScatterView</name>
    <message>
        <source>persona %1 (%2 vehicles)</source>
        <translation>Persona %1 (%2 Fahrzeuge)</translation>
    </message>
    <message>
        <source>cluster centres</source>
        <translation>Clusterzentren</translation>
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
    <name>ridescope::RainflowView</name>
    <message>
        <source>The wheel-force component whose rainflow matrices are shown</source>
        <translation>Die Radkraftkomponente, deren Rainflow-Matrizen gezeigt werden</translation>
    </message>
    <message>
        <source>What the estimate is compared with: the true forces of a simulated ride, or another ride with estimates</source>
        <translation>Womit die Schätzung verglichen wird: die wahren Kräfte einer simulierten Fahrt oder eine andere Fahrt mit Schätzungen</translation>
    </message>
    <message>
        <source>Component</source>
        <translation>Komponente</translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation>Vergleichen mit</translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation>Zyklen</translation>
    </message>
    <message>
        <source>Upward crossings</source>
        <translation>Aufwärtsüberschreitungen</translation>
    </message>
    <message>
        <source>From-to</source>
        <translation>Von-Nach</translation>
    </message>
    <message>
        <source>Range-mean</source>
        <translation>Schwingbreite-Mittelwert</translation>
    </message>
    <message>
        <source>Level crossings</source>
        <translation>Klassengrenzenüberschreitungen</translation>
    </message>
    <message>
        <source>d estimate</source>
        <translation>d Schätzung</translation>
    </message>
    <message>
        <source>d truth</source>
        <translation>d wahr</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>Verhältnis</translation>
    </message>
    <message>
        <source>Pseudo-damage d = Σ S^β of the counted amplitudes (eq. 2.56) and the ratio of the comparison to the estimate (Table 2.2)</source>
        <translation>Pseudoschädigung d = Σ S^β der gezählten Amplituden (Gl. 2.56) und das Verhältnis des Vergleichs zur Schätzung (Tabelle 2.2)</translation>
    </message>
    <message>
        <source>True forces (simulation)</source>
        <translation>Wahre Kräfte (Simulation)</translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its rainflow matrices</source>
        <translation>Kundenlasten einer Fahrt schätzen (Menü Fahrt), um ihre Rainflow-Matrizen zu sehen</translation>
    </message>
    <message>
        <source>Counted over %1 … %2 s (the selected range)</source>
        <translation>Gezählt über %1 … %2 s (der ausgewählte Bereich)</translation>
    </message>
    <message>
        <source>Counted over the whole ride; Shift+drag in the plots to count a range</source>
        <translation>Gezählt über die ganze Fahrt; Umschalt+Ziehen in den Diagrammen zählt einen Bereich</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>d %1</source>
        <translation>d %1</translation>
    </message>
    <message>
        <source>d truth / d est</source>
        <translation>d wahr / d Schätzung</translation>
    </message>
    <message>
        <source>To [N]</source>
        <translation>Nach [N]</translation>
    </message>
    <message>
        <source>From [N]</source>
        <translation>Von [N]</translation>
    </message>
    <message>
        <source>Mean [N]</source>
        <translation>Mittelwert [N]</translation>
    </message>
    <message>
        <source>Range [N]</source>
        <translation>Schwingbreite [N]</translation>
    </message>
    <message>
        <source>Level [N]</source>
        <translation>Niveau [N]</translation>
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
<context>
    <name>ridescope::ReadGpsTask</name>
    <message>
        <source>Reading %1</source>
        <translation>%1 wird gelesen</translation>
    </message>
</context>
<context>
    <name>ridescope::RideController</name>
    <message>
        <source>%1 (estimated)</source>
        <translation>%1 (geschätzt)</translation>
    </message>
</context>
<context>
    <name>ridescope::RoadClassStrip</name>
    <message>
        <source>ISO 8608 road class of each roughness window</source>
        <translation>Straßenklasse nach ISO 8608 jedes Unebenheitsfensters</translation>
    </message>
    <message>
        <source>t = %1–%2 s</source>
        <translation>t = %1–%2 s</translation>
    </message>
    <message>
        <source>Road class</source>
        <translation>Straßenklasse</translation>
    </message>
</context>
<context>
    <name>ridescope::RoadPsdView</name>
    <message>
        <source>Spatial frequency n [cycles/m]</source>
        <translation>Ortsfrequenz n [Zyklen/m]</translation>
    </message>
    <message>
        <source>Displacement PSD G_d(n) [m³]</source>
        <translation>Unebenheitsdichte G_d(n) [m³]</translation>
    </message>
    <message>
        <source>ISO 8608 class limits (eq. 3.12, w = 2)</source>
        <translation>Klassengrenzen nach ISO 8608 (Gl. 3.12, w = 2)</translation>
    </message>
    <message>
        <source>road PSD of the window, front and rear (eq. 4.1)</source>
        <translation>Unebenheitsdichte des Fensters, vorn und hinten (Gl. 4.1)</translation>
    </message>
    <message>
        <source>octave beyond the window&apos;s reach</source>
        <translation>Oktave außerhalb der Reichweite des Fensters</translation>
    </message>
    <message>
        <source>octave values (Table 3.3), classified by eq. 3.33</source>
        <translation>Oktavwerte (Tabelle 3.3), klassiert nach Gl. 3.33</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>ISO 8608 road class</source>
        <translation>Straßenklasse nach ISO 8608</translation>
    </message>
    <message>
        <source>Distance [km]</source>
        <translation>Strecke [km]</translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its road PSD and ISO 8608 classes</source>
        <translation>Kundenlasten einer Fahrt schätzen (Menü Fahrt), um ihre Unebenheitsdichte und ISO-8608-Klassen zu sehen</translation>
    </message>
    <message>
        <source>The road roughness of this ride was not estimated</source>
        <translation>Die Fahrbahnunebenheit dieser Fahrt wurde nicht geschätzt</translation>
    </message>
    <message>
        <source>The ride is shorter than one roughness window</source>
        <translation>Die Fahrt ist kürzer als ein Unebenheitsfenster</translation>
    </message>
    <message>
        <source>Place the cursor in the plots to see the road PSD of its window</source>
        <translation>Den Cursor in die Diagramme setzen, um die Unebenheitsdichte seines Fensters zu sehen</translation>
    </message>
    <message>
        <source>No roughness window at the cursor</source>
        <translation>Kein Unebenheitsfenster am Cursor</translation>
    </message>
    <message>
        <source>t = %1–%2 s</source>
        <translation>t = %1–%2 s</translation>
    </message>
    <message>
        <source>class %1 mean, G_d(n0) = %2 m³</source>
        <translation>Mittelwert der Klasse %1, G_d(n0) = %2 m³</translation>
    </message>
    <message>
        <source>Class %1 (confidence %2) at %3 km/h, %4</source>
        <translation>Klasse %1 (Konfidenz %2) bei %3 km/h, %4</translation>
    </message>
    <message>
        <source>Unknown class (%1), %2</source>
        <translation>Unbekannte Klasse (%1), %2</translation>
    </message>
    <message>
        <source>estimator off</source>
        <translation>Schätzer aus</translation>
    </message>
    <message>
        <source>%1 % unknown</source>
        <translation>%1 % unbekannt</translation>
    </message>
    <message>
        <source>Distance per class, selected %1–%2 s: %3 km, %4</source>
        <translation>Strecke je Klasse, Auswahl %1–%2 s: %3 km, %4</translation>
    </message>
    <message>
        <source>Distance per class, whole ride: %1 km, %2</source>
        <translation>Strecke je Klasse, ganze Fahrt: %1 km, %2</translation>
    </message>
</context>
<context>
    <name>ridescope::ScenarioEditor</name>
    <message>
        <source>Pothole</source>
        <translation>Schlagloch</translation>
    </message>
    <message>
        <source>Kerb</source>
        <translation>Bordstein</translation>
    </message>
    <message>
        <source>Speed table</source>
        <translation>Bodenschwelle</translation>
    </message>
    <message>
        <source>Rail crossing</source>
        <translation>Bahnübergang</translation>
    </message>
    <message>
        <source>New virtual ride</source>
        <translation>Neue virtuelle Fahrt</translation>
    </message>
    <message>
        <source>A vehicle preset, or the path of a vehicle file</source>
        <translation>Eine Fahrzeugvorlage oder der Pfad einer Fahrzeugdatei</translation>
    </message>
    <message>
        <source>The same seed gives the same ride</source>
        <translation>Derselbe Startwert ergibt dieselbe Fahrt</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Beladung</translation>
    </message>
    <message>
        <source>Rider (kg)</source>
        <translation>Fahrer (kg)</translation>
    </message>
    <message>
        <source>Passenger (kg)</source>
        <translation>Sozius (kg)</translation>
    </message>
    <message>
        <source>Luggage (kg)</source>
        <translation>Gepäck (kg)</translation>
    </message>
    <message>
        <source>Rider</source>
        <translation>Fahrer</translation>
    </message>
    <message>
        <source>Acceleration (m/s²)</source>
        <translation>Beschleunigung (m/s²)</translation>
    </message>
    <message>
        <source>Braking (m/s²)</source>
        <translation>Verzögerung (m/s²)</translation>
    </message>
    <message>
        <source>Maximum roll (°)</source>
        <translation>Größter Rollwinkel (°)</translation>
    </message>
    <message>
        <source>Length (m)</source>
        <translation>Länge (m)</translation>
    </message>
    <message>
        <source>Road class</source>
        <translation>Straßenklasse</translation>
    </message>
    <message>
        <source>Road profile (x,z CSV)</source>
        <translation>Straßenprofil (x,z-CSV)</translation>
    </message>
    <message>
        <source>Speed (km/h)</source>
        <translation>Geschwindigkeit (km/h)</translation>
    </message>
    <message>
        <source>Slope (%)</source>
        <translation>Steigung (%)</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>Kurven</translation>
    </message>
    <message>
        <source>A constant speed, &quot;60&quot;, or a constant acceleration over the segment, &quot;40–80&quot;</source>
        <translation>Eine konstante Geschwindigkeit, „60“, oder eine konstante Beschleunigung über den Abschnitt, „40–80“</translation>
    </message>
    <message>
        <source>Curves along the segment, for example &quot;100 m: R 40 m, 120° left, clothoid 20 m; 400 m: R 80 m, 90° right&quot;</source>
        <translation>Kurven im Abschnitt, zum Beispiel „100 m: R 40 m, 120° left, clothoid 20 m; 400 m: R 80 m, 90° right“ (Schlüsselwörter englisch)</translation>
    </message>
    <message>
        <source>A measured road profile that replaces the road class; empty for none</source>
        <translation>Ein gemessenes Straßenprofil anstelle der Straßenklasse; leer für keines</translation>
    </message>
    <message>
        <source>At (m)</source>
        <translation>Bei (m)</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Höhe (m)</translation>
    </message>
    <message>
        <source>The depth of a pothole</source>
        <translation>Die Tiefe eines Schlaglochs</translation>
    </message>
    <message>
        <source>Empty: the segment&apos;s speed</source>
        <translation>Leer: die Geschwindigkeit des Abschnitts</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Dauer (s)</translation>
    </message>
    <message>
        <source>Rider after (kg)</source>
        <translation>Fahrer danach (kg)</translation>
    </message>
    <message>
        <source>Passenger after (kg)</source>
        <translation>Sozius danach (kg)</translation>
    </message>
    <message>
        <source>Luggage after (kg)</source>
        <translation>Gepäck danach (kg)</translation>
    </message>
    <message>
        <source>The load from this stop on; empty: unchanged</source>
        <translation>Die Beladung ab diesem Halt; leer: unverändert</translation>
    </message>
    <message>
        <source>Add row</source>
        <translation>Zeile hinzufügen</translation>
    </message>
    <message>
        <source>Remove row</source>
        <translation>Zeile entfernen</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>Load scenario…</source>
        <translation>Szenario laden…</translation>
    </message>
    <message>
        <source>Save scenario…</source>
        <translation>Szenario speichern…</translation>
    </message>
    <message>
        <source>Segments</source>
        <translation>Abschnitte</translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation>Hindernisse</translation>
    </message>
    <message>
        <source>Stops</source>
        <translation>Halte</translation>
    </message>
    <message>
        <source>Virtual ride</source>
        <translation>Virtuelle Fahrt</translation>
    </message>
    <message>
        <source>key &apos;%1&apos;: %2</source>
        <translation>Schlüssel „%1“: %2</translation>
    </message>
    <message>
        <source>must be a whole number from 0 to 2^53, not &apos;%1&apos;</source>
        <translation>muss eine ganze Zahl von 0 bis 2^53 sein, nicht „%1“</translation>
    </message>
    <message>
        <source>unknown ISO 8608 class &apos;%1&apos; (A–H)</source>
        <translation>unbekannte Klasse nach ISO 8608 „%1“ (A–H)</translation>
    </message>
    <message>
        <source>expected &quot;AT m: R RADIUS m, ANGLE° left or right, clothoid LENGTH m&quot;, not &quot;%1&quot;</source>
        <translation>erwartet „AT m: R RADIUS m, ANGLE° left oder right, clothoid LENGTH m“, nicht „%1“</translation>
    </message>
    <message>
        <source>unknown obstacle type &apos;%1&apos; (pothole, kerb, speed_table, rail_crossing)</source>
        <translation>unbekannte Hindernisart „%1“ (pothole, kerb, speed_table, rail_crossing)</translation>
    </message>
    <message>
        <source>Load scenario</source>
        <translation>Szenario laden</translation>
    </message>
    <message>
        <source>Scenario files (*.json);;All files (*)</source>
        <translation>Szenariodateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>The scenario cannot be loaded:
%1</source>
        <translation>Das Szenario kann nicht geladen werden:
%1</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>Szenario speichern</translation>
    </message>
    <message>
        <source>The scenario cannot be saved:
%1</source>
        <translation>Das Szenario kann nicht gespeichert werden:
%1</translation>
    </message>
</context>
<context>
    <name>ridescope::SimulateTask</name>
    <message>
        <source>Simulating %1</source>
        <translation>%1 wird simuliert</translation>
    </message>
    <message>
        <source>key &apos;%1&apos;: %2</source>
        <translation>Schlüssel „%1“: %2</translation>
    </message>
</context>
<context>
    <name>ridescope::SlopeView</name>
    <message>
        <source>±2σ</source>
        <translation>±2σ</translation>
    </message>
    <message>
        <source>true slope</source>
        <translation>wahre Steigung</translation>
    </message>
    <message>
        <source>estimated slope</source>
        <translation>geschätzte Steigung</translation>
    </message>
    <message>
        <source>GPS altitude</source>
        <translation>GPS-Höhe</translation>
    </message>
    <message>
        <source>from estimated slope</source>
        <translation>aus geschätzter Steigung</translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its road slope and elevation</source>
        <translation>Kundenlasten einer Fahrt schätzen (Menü Fahrt), um ihre Fahrbahnsteigung und Höhe zu sehen</translation>
    </message>
    <message>
        <source>Slope [%]</source>
        <translation>Steigung [%]</translation>
    </message>
    <message>
        <source>Elevation [m]</source>
        <translation>Höhe [m]</translation>
    </message>
    <message>
        <source>from true slope</source>
        <translation>aus wahrer Steigung</translation>
    </message>
</context>
<context>
    <name>ridescope::TrainTask</name>
    <message>
        <source>Training %1</source>
        <translation>%1 wird trainiert</translation>
    </message>
    <message>
        <source>no labelled window: label some candidates first</source>
        <translation>kein gelabeltes Fenster: labeln Sie zuerst einige Kandidaten</translation>
    </message>
    <message>
        <source>no labelled window: %1</source>
        <translation>kein gelabeltes Fenster: %1</translation>
    </message>
</context>
<context>
    <name>ridescope::TrainingDialog</name>
    <message>
        <source>The labelled rides&apos; other windows are service loads</source>
        <translation>Die übrigen Fenster der gelabelten Fahrten sind Betriebslasten</translation>
    </message>
    <message>
        <source>Run cross-validation</source>
        <translation>Kreuzvalidierung starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Save model…</source>
        <translation>Modell speichern…</translation>
    </message>
    <message>
        <source>Use the model and re-detect open rides</source>
        <translation>Modell verwenden und offene Fahrten neu erkennen</translation>
    </message>
    <message>
        <source>Train the impact classifier</source>
        <translation>Stoßklassifikator trainieren</translation>
    </message>
    <message>
        <source>Stratified k-fold cross-validation: each class dealt into k folds</source>
        <translation>Stratifizierte k-fache Kreuzvalidierung: jede Klasse auf k Teilmengen verteilt</translation>
    </message>
    <message>
        <source>Section 4.5.3: the rides&apos; windows away from every label and every unlabelled candidate join the training set as service loads</source>
        <translation>Abschnitt 4.5.3: die Fenster der Fahrten abseits aller Labels und aller ungelabelten Kandidaten kommen als Betriebslasten in die Trainingsmenge</translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation>Klassifikator</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Verfahren:</translation>
    </message>
    <message>
        <source>Folds k:</source>
        <translation>Teilmengen k:</translation>
    </message>
    <message>
        <source>Nearest neighbours k:</source>
        <translation>Nächste Nachbarn k:</translation>
    </message>
    <message>
        <source>Tree leaves at most:</source>
        <translation>Höchstens Blätter:</translation>
    </message>
    <message>
        <source>Confusion matrix (Table 4.5)</source>
        <translation>Konfusionsmatrix (Tabelle 4.5)</translation>
    </message>
    <message>
        <source>TPR (%)</source>
        <translation>TPR (%)</translation>
    </message>
    <message>
        <source>PPV (%)</source>
        <translation>PPV (%)</translation>
    </message>
    <message>
        <source>Rows: actual class; columns: predicted class. TPR = correct / actual, PPV = correct / predicted; the corner is the accuracy. Out-of-fold predictions of every observation.</source>
        <translation>Zeilen: tatsächliche Klasse; Spalten: vorhergesagte Klasse. TPR = richtig / tatsächlich, PPV = richtig / vorhergesagt; in der Ecke die Genauigkeit. Vorhersagen jeder Beobachtung außerhalb ihrer Trainingsteilmengen.</translation>
    </message>
    <message>
        <source>Training set (Figure 4.10)</source>
        <translation>Trainingsmenge (Abbildung 4.10)</translation>
    </message>
    <message>
        <source>Decision surface</source>
        <translation>Entscheidungsfläche</translation>
    </message>
    <message>
        <source>Training set</source>
        <translation>Trainingsmenge</translation>
    </message>
    <message>
        <source>All classifiers (Figure 4.13)</source>
        <translation>Alle Klassifikatoren (Abbildung 4.13)</translation>
    </message>
    <message>
        <source>The labelling tool&apos;s candidates and the impact detection of the open rides use the trained model</source>
        <translation>Die Kandidaten des Labelwerkzeugs und die Stoßerkennung der offenen Fahrten verwenden das trainierte Modell</translation>
    </message>
    <message>
        <source>Save impact model</source>
        <translation>Stoßmodell speichern</translation>
    </message>
    <message>
        <source>Impact models (*.json)</source>
        <translation>Stoßmodelle (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the model</source>
        <translation>Das Modell kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Cannot train: %1</source>
        <translation>Training nicht möglich: %1</translation>
    </message>
    <message>
        <source>No labels yet: label candidates in the Labels dock, then run the cross-validation.</source>
        <translation>Noch keine Labels: labeln Sie Kandidaten im Labels-Dock, dann starten Sie die Kreuzvalidierung.</translation>
    </message>
    <message>
        <source>%1 in %2. Run the cross-validation to train.</source>
        <translation>%1 in %2. Starten Sie die Kreuzvalidierung, um zu trainieren.</translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n Label</numerusform>
            <numerusform>%n Labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n ride(s)</source>
        <translation>
            <numerusform>%n Fahrt</numerusform>
            <numerusform>%n Fahrten</numerusform>
        </translation>
    </message>
    <message>
        <source>Training set: %1 windows from %2, %3 service loads, %4 mild and %5 severe special events.</source>
        <translation>Trainingsmenge: %1 Fenster aus %2, %3 Betriebslasten, %4 leichte und %5 schwere Sonderereignisse.</translation>
    </message>
    <message>
        <source>Left out: %1</source>
        <translation>Ausgelassen: %1</translation>
    </message>
    <message numerus="yes">
        <source>(and %n more)</source>
        <translation>
            <numerusform>(und %n weitere)</numerusform>
            <numerusform>(und %n weitere)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: accuracy %2 % in %3-fold cross-validation</source>
        <translation>%1: Genauigkeit %2 % in %3-facher Kreuzvalidierung</translation>
    </message>
    <message>
        <source>Decision surface: %1</source>
        <translation>Entscheidungsfläche: %1</translation>
    </message>
    <message>
        <source>trained %1</source>
        <translation>trainiert: %1</translation>
    </message>
</context>
<context>
    <name>ridescope::WorkspaceController</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: the ride&apos;s file is missing; it was not opened</source>
        <translation>%1: die Datei der Fahrt fehlt; sie wurde nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: the file changed since the workspace was saved (sha256 %2 then); it was not opened</source>
        <translation>%1: die Datei hat sich geändert, seit der Arbeitsbereich gespeichert wurde (damals sha256 %2); sie wurde nicht geöffnet</translation>
    </message>
    <message>
        <source>%1 opened with the channel map of logger %2, which the workspace did not use</source>
        <translation>%1 wurde mit der Kanalzuordnung des Loggers %2 geöffnet, die der Arbeitsbereich nicht verwendete</translation>
    </message>
    <message>
        <source>%1: the channel map of logger %2 is no longer saved</source>
        <translation>%1: die Kanalzuordnung des Loggers %2 ist nicht mehr gespeichert</translation>
    </message>
    <message>
        <source>%1: layout: %2</source>
        <translation>%1: Layout: %2</translation>
    </message>
    <message>
        <source>%1 has no channel %2</source>
        <translation>%1 hat keinen Kanal %2</translation>
    </message>
    <message>
        <source>Workspace not fully restored</source>
        <translation>Arbeitsbereich nicht vollständig wiederhergestellt</translation>
    </message>
    <message>
        <source>Not everything of the workspace could be restored.</source>
        <translation>Nicht alles am Arbeitsbereich konnte wiederhergestellt werden.</translation>
    </message>
    <message>
        <source>The workspace could not be saved: %1</source>
        <translation>Der Arbeitsbereich konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Restore the workspace?</source>
        <translation>Arbeitsbereich wiederherstellen?</translation>
    </message>
    <message>
        <source>ridescope did not close properly last time. Restore the workspace it saved automatically?</source>
        <translation>ridescope wurde zuletzt nicht ordnungsgemäß beendet. Den automatisch gespeicherten Arbeitsbereich wiederherstellen?</translation>
    </message>
    <message>
        <source>Cannot restore the workspace</source>
        <translation>Arbeitsbereich kann nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <source>Save &amp;workspace</source>
        <translation>&amp;Arbeitsbereich speichern</translation>
    </message>
    <message>
        <source>Cannot save the workspace</source>
        <translation>Arbeitsbereich kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Save workspace &amp;as…</source>
        <translation>Arbeitsbereich speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Open wor&amp;kspace…</source>
        <translation>Arbeits&amp;bereich öffnen…</translation>
    </message>
    <message>
        <source>Recent workspa&amp;ces</source>
        <translation>Zuletzt geöffnete Arbeitsbereic&amp;he</translation>
    </message>
    <message>
        <source>Cannot open the workspace</source>
        <translation>Arbeitsbereich kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Save workspace</source>
        <translation>Arbeitsbereich speichern</translation>
    </message>
    <message>
        <source>Workspaces (*.rsw)</source>
        <translation>Arbeitsbereiche (*.rsw)</translation>
    </message>
    <message>
        <source>Open workspace</source>
        <translation>Arbeitsbereich öffnen</translation>
    </message>
    <message>
        <source>Workspaces (*.rsw);;All files (*)</source>
        <translation>Arbeitsbereiche (*.rsw);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Vehicle &amp;file…</source>
        <translation>Fahrzeug&amp;datei…</translation>
    </message>
    <message>
        <source>Vehicle file</source>
        <translation>Fahrzeugdatei</translation>
    </message>
    <message>
        <source>Vehicles (*.json);;All files (*)</source>
        <translation>Fahrzeuge (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1: the simulation was canceled; the simulated ride was not opened</source>
        <translation>%1: die Simulation wurde abgebrochen; die simulierte Fahrt wurde nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: the scenario file is missing; the simulated ride was not opened</source>
        <translation>%1: die Szenariodatei fehlt; die simulierte Fahrt wurde nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: the scenario file changed since the workspace was saved (sha256 %2 then); the simulated ride was not opened</source>
        <translation>%1: die Szenariodatei hat sich geändert, seit der Arbeitsbereich gespeichert wurde (damals sha256 %2); die simulierte Fahrt wurde nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: simulated from a scenario that is in no file; save the scenario and simulate it from its file to keep the ride</source>
        <translation>%1: aus einem Szenario simuliert, das in keiner Datei steht; speichern Sie das Szenario und simulieren Sie es aus seiner Datei, um die Fahrt zu behalten</translation>
    </message>
    <message>
        <source>Not saved in the workspace: %1</source>
        <translation>Nicht im Arbeitsbereich gespeichert: %1</translation>
    </message>
    <message>
        <source>%1: the estimate was canceled; it was not made again</source>
        <translation>%1: die Schätzung wurde abgebrochen; sie wurde nicht erneut erstellt</translation>
    </message>
    <message>
        <source>%1: the estimate could not be made again: %2</source>
        <translation>%1: die Schätzung konnte nicht erneut erstellt werden: %2</translation>
    </message>
    <message>
        <source>%1: not estimated again, as its ride was not restored</source>
        <translation>%1: nicht erneut geschätzt, da ihre Fahrt nicht wiederhergestellt wurde</translation>
    </message>
    <message>
        <source>%1 (estimated)</source>
        <translation>%1 (geschätzt)</translation>
    </message>
    <message>
        <source>%1: estimated from a ride the workspace does not hold; it is not saved</source>
        <translation>%1: aus einer Fahrt geschätzt, die der Arbeitsbereich nicht enthält; sie wird nicht gespeichert</translation>
    </message>
</context>
</TS>

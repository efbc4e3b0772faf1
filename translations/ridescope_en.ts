<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>PlotLayout</name>
    <message>
        <source>"%1": missing; this is not a plot layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1": unknown layout schema "%2" (expected "%3")</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1": expected "time" or "distance"</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1": expected an array of plots</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1": expected an object</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1": expected an array of channel names</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>"%1[%2]": expected a channel name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: not JSON at offset %2: %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: expected a JSON object</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>ridescope::ChannelBrowser</name>
    <message>
        <source>Channel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter channels</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Onboard</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ground truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Extra</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Derived</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>not a canonical channel</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n sample</numerusform><numerusform>%n samples</numerusform></translation>
    </message>
</context>
<context>
    <name>ridescope::LoadRideTask</name>
    <message>
        <source>Loading %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>ridescope::MainWindow</name>
    <message>
        <source>ridescope</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Statistics of the selected range</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Open ride…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Save layout…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Load layout…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Export plots as image…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>X axis: &amp;time</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>X axis: &amp;distance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Fit all</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;About ridescope</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>About ridescope</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>ridescope %1
Customer usage profiles of two-wheeled vehicles from ride logs.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Loading %1…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Loading %1 canceled</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cursor at %1 m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cursor at %1 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 — ridescope</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot open ride</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 could not be opened; nothing of it was loaded.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open ride</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ride logs (%1);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>This ride has no channel %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Layouts (*.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot save layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Load layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot load layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export plots</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 could not be written.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The language changes when ridescope starts next.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>ridescope::PlotArea</name>
    <message>
        <source>Drag channels here from the channel browser</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Distance [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ride plots</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove trace</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove plot</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Add plot</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fit all</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Clear selection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>X axis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Distance</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>ridescope::RangeStatsPanel</name>
    <message>
        <source>Trace</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Min</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Max</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RMS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Peak-to-peak</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Select a range with Shift+drag</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 %4 to %2 %4 (%3 %4)</source>
        <translation type="unfinished" />
    </message>
</context>
</TS>
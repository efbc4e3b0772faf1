<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>FigureExport</name>
    <message>
        <source>%1: cannot write this format (use %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the figure could not be drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FleetReport</name>
    <message>
        <source>Fleet report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profiles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantiles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bootstrap resamples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bootstrap seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Common mileage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of the vehicles with Q50, Q95 and Q99 (Figure 5.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 by %2 (Figure 5.4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time at level at %1 km (Figure 5.5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Median vehicle (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sum of the vehicles (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rainflow targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Personas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k = %1, mean silhouette %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Persona</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle ids</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The vehicles on %1 and %2 by persona, the centres marked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skipped inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ImpactClassNames</name>
    <message>
        <source>Service load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mild event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severe event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>service</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mild</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>severe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Service loads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mild special events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severe special events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#1 Logistic regression</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#2 Decision tree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#3 Linear discriminant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#4 Quadratic discriminant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#5 Naive Bayes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#6 SVM (linear)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#7 k nearest neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#8 SVM (quadratic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#9 SVM (Gaussian)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PlotLayout</name>
    <message>
        <source>&quot;%1&quot;: missing; this is not a plot layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unknown layout schema &quot;%2&quot; (expected &quot;%3&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected &quot;time&quot; or &quot;distance&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an array of plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: expected an array of channel names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1[%2]&quot;: expected a channel name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not JSON at offset %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: expected a JSON object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RideReport</name>
    <message>
        <source>Ride report: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels of the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass and slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass estimate (section 2.3.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time of valid acceleration events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elevation gain h_p (eq. 3.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elevation loss h_n (eq. 3.9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass convergence (Figure 2.11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road slope and elevation (Figures 2.9, 2.10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 curves; curviness %2 rad per km (eq. 3.7).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve map (Figures 3.10, 3.11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean radius (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curviness (rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road roughness (ISO 8608)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance (km)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel forces and pseudo-damage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudo-damage of eq. 2.56 with the exponent β = %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudo-damage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rainflow matrices of %1 (Figure 2.15)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Special events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 special events.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x1 (α, z-score)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x2 (ṡ, z-score)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle and tuning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inputs and software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RoadWindows</name>
    <message>
        <source>a signal is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed below %1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cornering: yaw rate above %1 rad/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>accelerating or braking harder than %1 m/s²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no octave band reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown: estimator off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>class %1 (confidence %2), %3 km/h</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::AnalyzeTask</name>
    <message>
        <source>Analysing %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing could be estimated</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::AttachGpsTask</name>
    <message>
        <source>Attaching %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::BodeView</name>
    <message>
        <source>follow the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> km/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The speed is the mean speed of the road roughness window under the plots&apos; cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnitude [–]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phase [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H_ft: front wheel travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H_rr: rear wheel travel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z_s: sprung mass at the COG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The vehicle %1 was analysed with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The reference vehicle: no analysed ride is shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No vehicle to draw the transfer functions of: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: sprung mass %2 kg, wheelbase p = %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, rear delay τ = p / v = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bounce</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>front wheel hop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rear wheel hop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 Hz</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelBrowser</name>
    <message>
        <source>Channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Onboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extra</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a canonical channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n sample</numerusform>
            <numerusform>%n samples</numerusform>
        </translation>
    </message>
    <message>
        <source>Estimated force parts</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelMapController</name>
    <message>
        <source>Channels are mapped on a ride as it was loaded; map them there and estimate again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The channel map could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ride was closed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapping the channels of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (channel map of logger %2, saved)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The channel map of logger %1 was not applied: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (channel map of logger %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::ChannelMapDialog</name>
    <message>
        <source>Map channels of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the canonical channel each of the logger&apos;s channels stands for, and the unit it is in (or a factor and an offset: value · factor + offset). The map is saved for the logger: its next files open mapped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name the map is saved under; any file whose channels it names opens with it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Logger:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First value mapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(as it is)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The channel stays as the file has it, an extra channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>factor, offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit the file&apos;s values are in, converted to the target&apos;s unit; empty: the factor and offset apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value · factor + offset, in the target&apos;s unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not valid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a target for at least one channel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the logger a name: the map is saved under it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::CompareRidesDialog</name>
    <message>
        <source>Compare rides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time offset [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance offset [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Mark the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remembers where the cursor is: the event the other rides are aligned on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each ride is drawn shifted by its offset along the x-axis; what is read off its traces is read at its own time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Align at cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves this ride so that its point under the cursor lies on the mark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place the cursor on the event first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark at %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark at %1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::CurveMapView</name>
    <message>
        <source>GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <comment>north</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>East [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>North [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve detection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classification result (r̄_c, γ̄)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle fitted to the GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v̄ [km/h]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ̄ [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r̄_c [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>γ̄ [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c [rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean roll angle and the side the curve turns to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curviness c = ∫ κ dx over the curve (eq. 3.5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a ride to see its GPS track.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This ride has no GPS track (lat, lon)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature 1/r̄_c of the curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curviness c of the curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road curviness C per km</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 8608 road class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of the ride (Ride menu) to detect its curves.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m … %2 m of the ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature 1/r̄_c [1/km]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curviness c [rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: C = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road curviness C per %1 km [rad]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 8608 road class (grey: unknown)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed [km/h]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve %1 (%2)
r̄_c = %3 m   γ̄ = %4°   c = %5 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
Circle fitted to the GPS track: r = %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selected window</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::DecisionSurfaceView</name>
    <message>
        <source>x1 (angular wheel acceleration, standardised)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x2 (suspension travel velocity, standardised)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Misclassified (cross-validation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::EstimatorView</name>
    <message>
        <source>Distance [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::FeatureHistogramView</name>
    <message>
        <source>Vehicles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vehicles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % intervals</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::FleetDatabaseDialog</name>
    <message>
        <source>Open fleet database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>postgresql://USER@HOST:PORT/DBNAME or sqlite:PATH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store URL:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::FleetWindow</name>
    <message>
        <source>Fleet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantiles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grouped by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Personas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter the vehicles (id or any value)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no such figure (quantiles, groups, personas)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not JSON: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: schema: expected %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: store: only a SQLite store can be opened here, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: store: %2 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fleet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open fleet &amp;database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The vehicles of every profile of a fleet store, SQLite or PostgreSQL, read without writing to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the fleet store</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::GpsAttachController</name>
    <message>
        <source>A GPS track is attached to a ride as it was loaded; attach it there and estimate again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ride was closed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 attached: %2 fixes at an offset of %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The track and the ride do not both carry absolute time.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::GpsOffsetDialog</name>
    <message>
        <source>Attach GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 fixes from %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ride and the track both carry UTC times: an offset of 0 s aligns them; another offset corrects a clock that is off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ride carries no absolute time: the offset is the ride time of the track&apos;s first fix.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matching the GPS speed to the ride&apos;s speed suggests %1 s (r = %2, rms %3 m/s over %4 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The GPS speed could not be matched to the ride&apos;s speed (no speed channel v, or too little overlap).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the suggested offset</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::GroupBoxView</name>
    <message>
        <source>%1 (n = %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::HillinessView</name>
    <message>
        <source>Elevation [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H per km [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>uphill hₚ, Hₚ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>downhill hₙ, Hₙ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δh = hₚ + hₙ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GPS altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from true slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance [km]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see how hilly its roads are</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hilliness is counted over the distance travelled: the ride needs the speed channel &apos;v&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingCandidateModel</name>
    <message>
        <source>%1 by %2 at %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A label away from every candidate window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Above the service-load threshold and flagged by the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flagged by the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Above the service-load threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standardised peak-to-peak angular wheel acceleration (eq. 4.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standardised peak-to-peak suspension travel velocity (eq. 4.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The class the current model predicts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s score of its class minus the next best</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingController</name>
    <message>
        <source>bundled model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no labels file: choose one with Save labels as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No analysed ride is open to detect its special events again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n label</numerusform>
            <numerusform>%n labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n ride(s)</source>
        <translation>
            <numerusform>%n ride</numerusform>
            <numerusform>%n rides</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 was not opened from a file: only a ride file can be labelled (its labels name the file and its sha256).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 has changed since it was labelled (its sha256 is now %2…, the labels are of %3…). Its %n label(s) are shown read-only and are not attached to the changed file.</source>
        <translation>
            <numerusform>%1 has changed since it was labelled (its sha256 is now %2…, the labels are of %3…). Its %n label is shown read-only and is not attached to the changed file.</numerusform>
            <numerusform>%1 has changed since it was labelled (its sha256 is now %2…, the labels are of %3…). Its %n labels are shown read-only and are not attached to the changed file.</numerusform>
        </translation>
    </message>
    <message>
        <source>No candidates: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 candidates, %2 labelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This ride&apos;s labels are read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a candidate or place the cursor on the plots first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relabel %1 s as %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label %1 s as %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the label at %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Changed a label of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Service load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label the selected window a service load (0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mild</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label the selected window a mild special event (1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label the selected window a severe special event (2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the label of the selected window (Delete)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The next candidate (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The previous candidate (P)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo: %1 (Ctrl+Z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo: %1 (Ctrl+Shift+Z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open labels…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save labels &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use impact &amp;model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classify the candidates with a saved impact model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Train classifier…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-validate and train an impact classifier on the labels (Ctrl+T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save labels as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use impact model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Impact models (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot use the model</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::LabellingDock</name>
    <message>
        <source>Label the changed file anew</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review queue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ride:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your name or initials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded with every label you set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Author:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z ≥ </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A window is a candidate when x1 or x2 reaches this many standard deviations, or when the model classifies it as a special event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Candidates:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Windows not labelled yet first, those the model is least certain about first</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::LoadRideTask</name>
    <message>
        <source>Loading %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::MainWindow</name>
    <message>
        <source>ridescope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics of the selected range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open ride…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save layout…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Load layout…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X axis: &amp;time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X axis: &amp;distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About ridescope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About ridescope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ridescope %1
Customer usage profiles of two-wheeled vehicles from ride logs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %1 canceled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cursor at %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cursor at %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — ridescope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 could not be opened; nothing of it was loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ride logs (%1);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 not opened: a CAN log needs its DBC file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAN database for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAN databases (*.dbc);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This ride has no channel %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Layouts (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes when ridescope starts next.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New virtual ride…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Estimate customer loads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road slope, mass and wheel forces of the active ride (chapter 2), opened as a ride with its estimates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rainflow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope and elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass convergence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road PSD and ISO class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hilliness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transfer functions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attach &amp;GPS track…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attach GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GPS tracks (%1);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Puts a GPX or NMEA track on the active ride&apos;s clock as its lat, lon and alt channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot attach GPS track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot map channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HTML report (*.html);;PDF report (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report of the active ride&apos;s analysis: profile, figures, vehicle, tuning and input hashes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open fl&amp;eet…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open fleet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fleet summary (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the fleet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fleet window of a fleet.json written by ridescope fleet, with the vehicles of its store</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Map channels…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renames and converts the logger&apos;s channels onto the canonical ones; the next file of the logger opens mapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compare rides…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draws each open ride shifted by a time or distance offset, to compare rides side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The active ride has no analysis yet: Ride → Estimate customer loads first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a report is written as .html or .pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open fleet &amp;database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fleet window of every profile of a fleet store, SQLite or PostgreSQL (the URL of ridescope fleet --db)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::MassView</name>
    <message>
        <source>estimator paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>±5 % of true mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see how its mass estimate converges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>converged after %1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass [kg]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::PersonaScatterView</name>
    <message>
        <source>persona %1 (%2 vehicles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cluster centres</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::PlotArea</name>
    <message>
        <source>Drag channels here from the channel browser</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ride plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::RainflowView</name>
    <message>
        <source>The wheel-force component whose rainflow matrices are shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the estimate is compared with: the true forces of a simulated ride, or another ride with estimates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upward crossings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From-to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range-mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Level crossings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>d estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>d truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudo-damage d = Σ S^β of the counted amplitudes (eq. 2.56) and the ratio of the comparison to the estimate (Table 2.2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>True forces (simulation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its rainflow matrices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counted over %1 … %2 s (the selected range)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counted over the whole ride; Shift+drag in the plots to count a range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>d %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>d truth / d est</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>To [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Level [N]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::RangeStatsPanel</name>
    <message>
        <source>Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak-to-peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a range with Shift+drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %4 to %2 %4 (%3 %4)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::ReadGpsTask</name>
    <message>
        <source>Reading %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::RideController</name>
    <message>
        <source>%1 (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::RoadClassStrip</name>
    <message>
        <source>ISO 8608 road class of each roughness window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = %1–%2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road class</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::RoadPsdView</name>
    <message>
        <source>Spatial frequency n [cycles/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Displacement PSD G_d(n) [m³]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 8608 class limits (eq. 3.12, w = 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>road PSD of the window, front and rear (eq. 4.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>octave beyond the window&apos;s reach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>octave values (Table 3.3), classified by eq. 3.33</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO 8608 road class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance [km]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its road PSD and ISO 8608 classes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The road roughness of this ride was not estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ride is shorter than one roughness window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place the cursor in the plots to see the road PSD of its window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No roughness window at the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t = %1–%2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>class %1 mean, G_d(n0) = %2 m³</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Class %1 (confidence %2) at %3 km/h, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown class (%1), %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimator off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance per class, selected %1–%2 s: %3 km, %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance per class, whole ride: %1 km, %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::ScenarioEditor</name>
    <message>
        <source>Pothole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kerb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rail crossing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New virtual ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A vehicle preset, or the path of a vehicle file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same seed gives the same ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rider (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passenger (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Luggage (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rider</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceleration (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Braking (m/s²)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum roll (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Road profile (x,z CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed (km/h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A constant speed, &quot;60&quot;, or a constant acceleration over the segment, &quot;40–80&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves along the segment, for example &quot;100 m: R 40 m, 120° left, clothoid 20 m; 400 m: R 80 m, 90° right&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A measured road profile that replaces the road class; empty for none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The depth of a pothole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty: the segment&apos;s speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rider after (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passenger after (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Luggage after (kg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The load from this stop on; empty: unchanged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load scenario…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save scenario…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Obstacles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Virtual ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a whole number from 0 to 2^53, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown ISO 8608 class &apos;%1&apos; (A–H)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;AT m: R RADIUS m, ANGLE° left or right, clothoid LENGTH m&quot;, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown obstacle type &apos;%1&apos; (pothole, kerb, speed_table, rail_crossing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario files (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scenario cannot be loaded:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scenario cannot be saved:
%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::SimulateTask</name>
    <message>
        <source>Simulating %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::SlopeView</name>
    <message>
        <source>±2σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GPS altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from estimated slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the customer loads of a ride (Ride menu) to see its road slope and elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slope [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elevation [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from true slope</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::TrainTask</name>
    <message>
        <source>Training %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no labelled window: label some candidates first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no labelled window: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::TrainingDialog</name>
    <message>
        <source>The labelled rides&apos; other windows are service loads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run cross-validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the model and re-detect open rides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Train the impact classifier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stratified k-fold cross-validation: each class dealt into k folds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Section 4.5.3: the rides&apos; windows away from every label and every unlabelled candidate join the training set as service loads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classifier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folds k:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest neighbours k:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tree leaves at most:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confusion matrix (Table 4.5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TPR (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PPV (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rows: actual class; columns: predicted class. TPR = correct / actual, PPV = correct / predicted; the corner is the accuracy. Out-of-fold predictions of every observation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training set (Figure 4.10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All classifiers (Figure 4.13)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The labelling tool&apos;s candidates and the impact detection of the open rides use the trained model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save impact model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Impact models (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canceled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot train: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No labels yet: label candidates in the Labels dock, then run the cross-validation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 in %2. Run the cross-validation to train.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n label</numerusform>
            <numerusform>%n labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n ride(s)</source>
        <translation>
            <numerusform>%n ride</numerusform>
            <numerusform>%n rides</numerusform>
        </translation>
    </message>
    <message>
        <source>Training set: %1 windows from %2, %3 service loads, %4 mild and %5 severe special events.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>(and %n more)</source>
        <translation>
            <numerusform>(and %n more)</numerusform>
            <numerusform>(and %n more)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: accuracy %2 % in %3-fold cross-validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Decision surface: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trained %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ridescope::WorkspaceController</name>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the ride&apos;s file is missing; it was not opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file changed since the workspace was saved (sha256 %2 then); it was not opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 opened with the channel map of logger %2, which the workspace did not use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the channel map of logger %2 is no longer saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: layout: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no channel %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace not fully restored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not everything of the workspace could be restored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The workspace could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore the workspace?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ridescope did not close properly last time. Restore the workspace it saved automatically?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot restore the workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save workspace &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open wor&amp;kspace…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent workspa&amp;ces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspaces (*.rsw)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspaces (*.rsw);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle &amp;file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicle file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vehicles (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the simulation was canceled; the simulated ride was not opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the scenario file is missing; the simulated ride was not opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the scenario file changed since the workspace was saved (sha256 %2 then); the simulated ride was not opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: simulated from a scenario that is in no file; save the scenario and simulate it from its file to keep the ride</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved in the workspace: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the estimate was canceled; it was not made again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the estimate could not be made again: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not estimated again, as its ride was not restored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: estimated from a ride the workspace does not hold; it is not saved</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>

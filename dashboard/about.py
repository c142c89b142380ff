"""The About panel: the model in words and equations (plain HTML, rendered offline)."""

ABOUT_HTML = """
<div class="about">
<h2>The single-segment rigid-body model</h2>
<p>The pedestrian is one rigid body of mass M<sub>p</sub> and radius of gyration k. The car
(mass M<sub>c</sub>, speed V<sub>ci</sub>) strikes it at the top of the bonnet leading edge P0,
a height h below the body's centre of gravity (c.g.). That <b>primary impact</b> sets the body
moving and turning towards the car; it then flies freely until its head meets the car's upper
surface, straightened into a <b>secant line</b> at angle α: the <b>secondary impact</b>.</p>

<h3>Primary impact (paper eqs 1–4)</h3>
<p>With D = k²(M<sub>c</sub> + M<sub>p</sub>) + M<sub>c</sub>h²:</p>
<ul>
<li>c.g. horizontal speed V<sub>ph</sub> = V<sub>ci</sub> M<sub>c</sub>k² / D (1)</li>
<li>closing speed of the car on the c.g. V<sub>r</sub> = V<sub>ci</sub> M<sub>c</sub>h² / D (2)</li>
<li>rotation towards the car ω = V<sub>ci</sub> M<sub>c</sub>h / D (3)</li>
<li>upward c.g. speed V<sub>pv</sub> = b<sub>w</sub> ω (4), b<sub>w</sub> being the horizontal
distance from the contact point to the c.g.</li>
</ul>
<p>Eq 4 is an extra assumption (the body pivots on the bonnet edge): a horizontal impulse alone
lifts nothing. The <i>Primary impact assumption</i> menu shows what it changes:
<b>paper</b> (as printed), <b>frictionless</b> (V<sub>pv</sub> = 0) or <b>sticking</b>
(a consistent no-slip impulse, k² → k² + b<sub>w</sub>²).</p>

<h3>Flight and head contact (eqs 5–11)</h3>
<p>In the car's frame the c.g. moves rearwards at V<sub>r</sub> and up at V<sub>pv</sub>,
falls under gravity g, and a braking car (deceleration μ<sub>c</sub>g) pulls it forwards; the
body turns at constant ω. The head centre, d<sub>c</sub> from the c.g., meets the secant line
after rotating through θ, at time</p>
<p class="eq">t<sub>hc</sub> = { 2 N(θ) / [g (1 − μ<sub>c</sub> tanα)] }<sup>½</sup> (5),
with N(θ) = (b − h tanα)θ + h + b<sub>w</sub> tanα − d<sub>c</sub> tanα sinθ + d<sub>c</sub> cosθ</p>
<p>and V<sub>ci</sub> = θD / (M<sub>c</sub> h t<sub>hc</sub>) (6) gives the impact speed for each θ.
The head strikes C<sub>h</sub> = hθ + d<sub>c</sub> sinθ − ½μ<sub>c</sub>g t<sub>hc</sub>² − b<sub>w</sub>
behind the bonnet edge (7), at a wrap-around distance d<sub>b</sub> + C<sub>h</sub>/cosα from
the ground (8), with velocity relative to the car
V<sub>rh</sub> = ω(h + d<sub>c</sub> cosθ) − μ<sub>c</sub>g t<sub>hc</sub> (9) rearwards and
V<sub>rv</sub> = ω(d<sub>c</sub> sinθ − b) + g t<sub>hc</sub> (10) downwards;
V<sub>t</sub> = (V<sub>rh</sub>² + V<sub>rv</sub>²)<sup>½</sup> (11).</p>
<p>Only the <b>first</b> contact counts: at higher speeds the equations have later roots, where
the head would pass back out through the line. Where the head never reaches the line, where a
braked car stops first, or where the bonnet edge is above the c.g. (a child, a tall SUV), the
plots are shaded grey and the readout says why.</p>

<h3>Braking dive</h3>
<p>Braking pitches the car nose-down: tan Δα = μ<sub>c</sub>g h<sub>c</sub> /
(ω<sub>b</sub>² WB² F.A.(1 − F.A.)) and Δd<sub>b</sub> = −(WB(1 − F.A.) + O<sub>h</sub>) tanΔα,
with bounce frequency ω<sub>b</sub> = 2πf<sub>b</sub>, wheelbase WB, front-axle share F.A.,
front overhang O<sub>h</sub> and car c.g. height h<sub>c</sub>.</p>

<h3>Errata: where this differs from the printed paper</h3>
<ul>
<li>Eq 5: the paper prints g(1 <b>+</b> μ<sub>c</sub> tanα); braking pulls the pedestrian away from
the rising line, so it is g(1 <b>−</b> μ<sub>c</sub> tanα).</li>
<li>Eqs 9 and 10: the paper's arm d<sub>h</sub> (c.g. to top of head) is d<sub>c</sub>
(c.g. to head centre), the point that is on the line.</li>
<li>§7: "the bonnet drops 0.1 m and its angle rises 2.1°" cannot both hold for a plausible car;
the default car gives −0.071 m and +2.13°.</li>
</ul>
<p>Every equation is checked against a numerical integration of the flight.</p>
</div>
"""

within Oleo.Tyres;
model StringTyre
  "Somieski / von Schlippe stretched-string tyre: der(y) + V/sigma y = V psi + (e - a) der(psi), alpha = y/sigma, F_y saturating at zeta, M_z vanishing beyond alpha_g, tread-width damping kappa/V"
  import SI = Oleo.Units;
  extends Oleo.Tyres.Interfaces.PartialCasterTyre(
    kappa = -0.15*a^2*c_Fa*F_z);

  parameter SI.Force F_z(min = 0) = 9000 "Vertical tyre force";
  parameter Real c_Fa(unit = "1/rad") = 20 "Side force derivative per unit vertical force, dF_y/dalpha / F_z at alpha = 0";
  parameter Real c_Ma(unit = "m/rad") = -2 "Self-aligning moment derivative per unit vertical force, dM_z/dalpha / F_z at alpha = 0";
  parameter SI.Angle zeta = 5*Modelica.Constants.pi/180 "Limit angle of the side force: F_y saturates for |alpha| >= zeta";
  parameter SI.Angle alpha_g = 10*Modelica.Constants.pi/180 "Limit angle of the self-aligning moment: M_z = 0 for |alpha| >= alpha_g";
  parameter SI.Length y_0 = 0 "Initial lateral deflection of the leading contact point";

  SI.Length y(start = y_0, fixed = true)
    "Lateral deflection of the tyre's leading contact point from the wheel plane, against the undisturbed ground track";
  SI.Length y_l "Deflection of the leading contact point including the track's lateral shift, y + y_shift";

equation
  // Stretched string, straight-tangent approximation (thesis eq. 2.7)
  // with the ground track shifted sideways by y_shift (0 unless use_lateral_shift)
  y_l = y + y_shift;
  der(y) + V/sigma*y_l = V*psi + (e - a)*omega;
  alpha = y_l/sigma;
  // Side force: linear up to zeta, saturated beyond (eq. 2.3 with its level corrected to zeta)
  F_y = c_Fa*F_z*smooth(0, noEvent(if alpha > zeta then zeta elseif alpha < -zeta then -zeta else alpha));
  // Self-aligning moment: a sine arch vanishing beyond alpha_g (eq. 2.4 with its limit corrected to alpha_g)
  M_z = c_Ma*F_z*alpha_g/Modelica.Constants.pi*smooth(0, noEvent(if abs(alpha) < alpha_g then sin(Modelica.Constants.pi*alpha/alpha_g) else 0));

  annotation(Documentation(info = "<html>
<p>Somieski's tyre (G. Somieski 1997, as restated in the thesis, Table 2.1 and eqs. 2.2-2.7;
the same laws as <code>models/ShimmySomieski.mo</code>): a massless stretched string of
contact length 2a in the straight-tangent approximation (von Schlippe). State: y, the lateral
deflection of the leading contact point from the wheel plane. Units SI, angles in rad.</p>
<pre>
  der(y) + (V/sigma) y_l = V psi + (e - a) der(psi)                            (2.7)
  y_l   = y + y_shift      (y_shift: the track's lateral shift, 0 by default)
  alpha = y_l / sigma
  F_y   = c_Fa F_z clamp(alpha, -zeta, zeta)                                    (2.3)
  M_z   = c_Ma F_z (alpha_g/pi) sin(pi alpha/alpha_g)   for |alpha| &lt; alpha_g
        = 0                                             for |alpha| &gt;= alpha_g  (2.4)
  M_pivot = M_z - e F_y + (kappa/V) der(psi),   flange_a.tau = -M_pivot        (2.2, 2.5)
  kappa = -0.15 a^2 c_Fa F_z   (default; -270 N.m2/rad with Table 2.1)
</pre>
<p>Dividing eq. 2.7 by V shows the relaxation common to <code>Oleo.Tyres</code>:
sigma/V der(alpha) + alpha = alpha_kin with alpha_kin = psi + (e - a) der(psi)/V.
Signs: see <code>Interfaces.PartialCasterTyre</code>; with the defaults F_y has the sign of
alpha (c_Fa &gt; 0) and M_z the opposite one (c_Ma &lt; 0). Small slip: F_y = c_Fa F_z alpha,
M_z = c_Ma F_z alpha.</p>
<p><b>Corrections to the thesis</b> (as in <code>models/ShimmySomieski.mo</code>): eq. 2.3
saturates at c_Fa alpha_g F_z, continuity requires c_Fa zeta F_z; eq. 2.4 limits M_z at
|alpha| &lt;= zeta, the arch reaches zero at alpha_g (Fig. 2.3).</p>
<p><b>Nonlinearities.</b> Both laws are Somieski's piecewise laws, continuous (C0) with kinks
at alpha = +-zeta (F_y) and +-alpha_g (M_z). They are kept exact, not regularised, and
wrapped in <code>smooth(0, noEvent(...))</code>: noEvent because a kink needs no event
(nothing jumps; the integrator only takes smaller steps there), smooth(0, ...) to tell tools
the expression is continuous. A tanh saturation would keep the slope at alpha = 0 (and so the
linearisation) but change the force between 0 and zeta and with it the limit cycle.</p>
<p>Start: y(0) = y_0 (fixed); a non-zero y_0 is the lateral disturbance that starts shimmy.</p>
</html>"));
end StringTyre;

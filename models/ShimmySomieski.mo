model ShimmySomieski
  "Somieski's nose landing gear shimmy model: castered wheel on a torsion link, stretched-string tyre; its piecewise tyre laws kept exact and event-free with smooth(0, noEvent(if ...)) (see Documentation)"

  // Reference: G. Somieski, Shimmy analysis of a simple aircraft nose landing gear model
  // using different mathematical methods (1997), as restated in the thesis in
  // shared/seed (Table 2.1 and eqs. 2.1-2.8, 2.13). The equations below are derived from
  // the physics; the thesis's typos are listed in the Documentation annotation.
  //
  // Balance: 10 unknowns (psi, omega, y, alpha, F_y, M_z, M_1, M_2, M_3, M_4),
  // 10 equations; 3 states (psi, omega, y), all with fixed start values. The top-level
  // input u (actuator torque) is known from outside, not an unknown.

  constant Real pi = 3.14159265358979323846 "Archimedes' constant (local: the model uses no library)";

  // Table 2.1
  parameter Real a(unit = "m") = 0.1 "Half contact length of the tyre";
  parameter Real e(unit = "m") = 0.1 "Caster length: pivot axis to contact centre (trailing)";
  parameter Real I_z(unit = "kg.m2", min = 0) = 1 "Moment of inertia of the gear about the vertical pivot axis";
  parameter Real F_z(unit = "N", min = 0) = 9000 "Vertical tyre force";
  parameter Real c(unit = "N.m/rad") = -1e4
    "Torsional spring rate of the torsion link (Table 2.1; the thesis's Fig. 2.5 needs -1e5)";
  parameter Real k(unit = "N.m.s/rad") = -40 "Torsional damping constant (Table 2.1: 0 to -50)";
  parameter Real c_Fa(unit = "1/rad") = 20 "Side force derivative per unit vertical force";
  parameter Real c_Ma(unit = "m/rad") = -2 "Self-aligning moment derivative per unit vertical force";
  parameter Real kappa(unit = "N.m2/rad") = -0.15*a^2*c_Fa*F_z
    "Tread width moment constant, -0.15 a^2 c_Fa F_z (= -270 with the defaults, as in Table 2.1)";
  parameter Real sigma(unit = "m", min = 0) = 0.3 "Relaxation length of the tyre";
  parameter Real alpha_g(unit = "rad") = 10*pi/180 "Limit angle of the self-aligning moment (10 deg)";
  parameter Real zeta(unit = "rad") = 5*pi/180 "Limit angle of the side force (5 deg)";

  // Operating point and disturbance
  parameter Real V(unit = "m/s", min = 0) = 100 "Taxiing velocity (must be > 0)";
  parameter Real psi_0(unit = "rad") = 0 "Initial yaw angle";
  parameter Real y_0(unit = "m") = 1e-3
    "Initial lateral deflection of the leading contact point (the disturbance)";

  input Real u(unit = "N.m", start = 0)
    "Actuating (steering) torque about the pivot axis: the control input of eq. 2.13 (its start value 0 applies when nothing drives it)";

  Real psi(unit = "rad", start = psi_0, fixed = true) "Yaw angle of the wheel about the pivot axis";
  Real omega(unit = "rad/s", start = 0, fixed = true) "Yaw rate, d(psi)/dt";
  Real y(unit = "m", start = y_0, fixed = true)
    "Lateral deflection of the tyre's leading contact point from the wheel plane";
  Real alpha(unit = "rad") "Slip angle of the tyre, y/sigma";
  Real F_y(unit = "N") "Lateral tyre force (saturates at |alpha| = zeta)";
  Real M_z(unit = "N.m") "Self-aligning tyre moment (vanishes for |alpha| >= alpha_g)";
  Real M_1(unit = "N.m") "Torsion link spring moment";
  Real M_2(unit = "N.m") "Viscous friction moment of the shock absorber bearing";
  Real M_3(unit = "N.m") "Tyre moment about the pivot axis";
  Real M_4(unit = "N.m") "Tyre tread width damping moment";

equation
  // Yaw dynamics about the pivot axis (eq. 2.1)
  der(psi) = omega;
  I_z*der(omega) = M_1 + M_2 + M_3 + M_4 + u;

  // Moments (eqs. 2.1, 2.2, 2.5)
  M_1 = c*psi;
  M_2 = k*omega;
  M_3 = M_z - e*F_y;
  M_4 = kappa/V*omega;

  // Stretched-string tyre, straight-tangent approximation (eqs. 2.6, 2.7): the leading
  // contact point sits e - a behind the pivot, so its wheel-plane lateral velocity is
  // -(e - a)*omega; the string relaxes over sigma.
  der(y) + V/sigma*y = V*psi + (e - a)*omega;
  alpha = y/sigma;

  // Side force, linear up to zeta and saturated beyond (eq. 2.3, level corrected to zeta)
  F_y = c_Fa*F_z*smooth(0, noEvent(if alpha > zeta then zeta elseif alpha < -zeta then -zeta else alpha));

  // Self-aligning moment, a sine arch that vanishes beyond alpha_g (eq. 2.4, limit
  // corrected to alpha_g)
  M_z = c_Ma*F_z*alpha_g/pi*smooth(0, noEvent(if abs(alpha) < alpha_g then sin(pi*alpha/alpha_g) else 0));

  annotation (
    experiment(StopTime = 2, Interval = 0.001, Tolerance = 1e-6),
    Documentation(info = "<html>
<p>Top view: the wheel trails the vertical pivot axis by the caster length e; the aircraft
moves forward at V. psi is the yaw angle of the wheel about the pivot, y the lateral
deflection of the tyre's leading contact point from the wheel plane, alpha = y/sigma the
slip angle (the thesis's small-angle form, not atan). All moments are positive in the
direction of psi.</p>
<pre>
  I_z der(omega) = c psi + k omega + (M_z - e F_y) + (kappa/V) omega + u
  der(y) + (V/sigma) y = V psi + (e - a) omega
  F_y = c_Fa F_z clamp(alpha, -zeta, zeta)
  M_z = c_Ma F_z (alpha_g/pi) sin(pi alpha/alpha_g)   for |alpha| &lt; alpha_g, else 0
</pre>
<p>Linearised at rest (eq. 2.13): A = [0, 1, 0; c/I_z, (k + kappa/V)/I_z,
F_z (c_Ma - e c_Fa)/(sigma I_z); V, e - a, -V/sigma], B = [0; 1/I_z; 0] for the input u
(the thesis's B = [0; 1; 0] has I_z = 1).</p>
<p><b>Nonlinearities.</b> Both tyre characteristics are written exactly as Somieski's
piecewise laws, which are continuous (C0) with kinks at +-zeta and +-alpha_g. They are
wrapped in smooth(0, noEvent(...)): noEvent because a kink needs no event (no state or
derivative jumps, the integrator only takes smaller steps there), smooth(0, ...) to tell
tools the expression is continuous. A tanh form such as zeta tanh(alpha/zeta) was not used:
it has the same slope at alpha = 0 (so the linearisation is unchanged) but a different force
between 0 and zeta, which changes the limit-cycle amplitude.</p>
<p><b>Corrections to the thesis.</b> Eq. 2.3 saturates at c_Fa alpha_g F_z; continuity
requires c_Fa zeta F_z. Eq. 2.4 limits M_z at |alpha| &lt;= zeta; the sine arch reaches zero
at alpha_g (Fig. 2.3), so the limit is alpha_g. Eq. 2.8 writes y_l/theta for y_l/sigma and
multiplies the tyre term by x_3 once more. Eq. 2.14's a_3 should be
F_z (c_Ma - e c_Fa)/(sigma I_z). Table 2.1 units: e is in m, c in N.m/rad, k in N.m.s/rad.</p>
<p><b>Spring rate.</b> The default c = -1e4 N.m/rad is Table 2.1's value. With it and
k = -40 the linear model is unstable from about 7.8 to 246.8 m/s (at V = 100 m/s the least
stable pair is 16.3 +- 193.0j 1/s, 30.7 Hz). The unstable range of about 51-206 m/s that the
thesis reports (Fig. 2.5, k = -40) follows from eq. 2.13 only with c = -1e5 N.m/rad
(then 51.9 to 205.1 m/s, and 54.6 Hz at 100 m/s), the value public re-implementations of Somieski's model use.
Override with c = -1e5 to reproduce Fig. 2.5.</p>
<p><b>Disturbance.</b> The thesis disturbs the gear with a pulse of lateral tyre shift; here
the equivalent free response starts from y(0) = y_0. With the defaults it grows into a limit
cycle of about 10 deg yaw amplitude (about 8 deg with c = -1e5).</p>
</html>"));
end ShimmySomieski;

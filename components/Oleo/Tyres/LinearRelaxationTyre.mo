within Oleo.Tyres;
model LinearRelaxationTyre
  "Linear tyre with first-order relaxation: sigma/V der(alpha) + alpha = alpha_kin, F_y = C_Fa alpha, M_z = C_Ma alpha"
  import SI = Oleo.Units;
  extends Oleo.Tyres.Interfaces.PartialCasterTyre(
    kappa = -0.15*a^2*C_Fa,
    alpha(start = alpha_0, fixed = true));

  parameter Real C_Fa(unit = "N/rad") = 20*9000 "Cornering stiffness, dF_y/dalpha (> 0)";
  parameter Real C_Ma(unit = "N.m/rad") = -2*9000 "Aligning stiffness, dM_z/dalpha (< 0: aligning; -C_Ma/C_Fa is the pneumatic trail)";
  parameter SI.Angle alpha_0 = 0 "Initial slip angle";

  SI.Angle alpha_s "Relaxed slip against the undisturbed ground track (alpha without the lateral shift)";
equation
  // Relaxation against the ground track; a lateral shift of the track adds y_shift/sigma
  // to the slip (y_shift = 0 unless use_lateral_shift, see Interfaces.PartialCasterTyre)
  alpha = alpha_s + y_shift/sigma;
  sigma/V*der(alpha_s) + alpha = alpha_kin;
  F_y = C_Fa*alpha;
  M_z = C_Ma*alpha;

  annotation(Documentation(info = "<html>
<p>The linear tyre with a relaxation length (Pacejka, <i>Tyre and Vehicle Dynamics</i>,
first-order relaxation of the slip angle). Units SI, angles in rad:</p>
<pre>
  sigma/V der(alpha) + alpha = alpha_kin
  alpha_kin = psi + (e - a) der(psi)/V
  F_y = C_Fa alpha
  M_z = C_Ma alpha
  M_pivot = M_z - e F_y + (kappa/V) der(psi),   flange_a.tau = -M_pivot
  kappa = -0.15 a^2 C_Fa   (default, Somieski's tread-width moment constant)
</pre>
<p><b>Kinematic slip angle.</b> alpha_kin is the slip angle of the leading contact point of
a wheel trailing the pivot by e with half contact length a: the wheel plane is yawed by psi
against the direction of travel, and the leading point, e - a behind the pivot, moves
sideways at -(e - a) der(psi), which adds (e - a) der(psi)/V (the thesis's eq. 2.6 with
y_c = -e psi, divided by V). With the defaults
this tyre is exactly the linearisation of <code>StringTyre</code> at alpha = 0
(C_Fa = c_Fa F_z, C_Ma = c_Ma F_z, Table 2.1). Set a = 0 for the classical single-point
model whose slip is taken at the contact centre (alpha_kin = psi + e der(psi)/V).</p>
<p>Response to a step of alpha_kin from 0 to alpha_1 at constant V:
alpha(t) = alpha_1 (1 - exp(-V t/sigma)). Signs: see
<code>Interfaces.PartialCasterTyre</code>. Start: alpha(0) = alpha_0 (fixed). No
nonlinearity, no regularisation.</p>
</html>"));
end LinearRelaxationTyre;

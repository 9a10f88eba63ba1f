model ShimmyPid
  "Closed loop of thesis section 5.1: the pulse-disturbed Somieski gear (ShimmyPulse) with a PID on the yaw angle and the low-pass of eq. 5.2 driving the steering torque"

  // Loop: e = psi_ref - psi with psi_ref = 0, u = PID(e) through the low-pass, plus an
  // external disturbance torque d (a top-level input, 0 unless driven; it makes the loop's
  // disturbance-to-angle response available to `oleo linearize --inputs d`).
  //
  // Gains: the thesis tuned them with MATLAB's toolbox and does not give them. These were
  // chosen here on the linearised loop at V = 100 m/s, c = -1e5 N.m/rad (the study's gear,
  // open loop 4.5 +- 343j 1/s): kp = 5e4 N.m/rad, Ti = 0.01 s, Td = 0.01 s and the
  // eq. 5.2 filter T_f = 1/400 s put every closed-loop pole left of -30 1/s. PI alone
  // (with_D = false) cannot stabilise the shimmy mode, as in the thesis's Fig. 5.1.

  import SI = Oleo.Units;

  parameter SI.Velocity V = 100 "Taxiing velocity";
  parameter SI.RotationalSpringConstant c(max = 0) = -1e5 "Torsion link spring rate, Somieski's sign (the study's value, see ShimmySomieski)";
  parameter SI.RotationalDampingConstant k(max = 0) = -40 "Torsion link damping, Somieski's sign";
  parameter Real kp(unit = "N.m/rad") = 5e4 "Proportional gain";
  parameter SI.Time Ti = 0.01 "Integral time constant";
  parameter SI.Time Td = 0.01 "Derivative time constant";
  parameter SI.Time T_f = 1/400 "Low-pass time constant (eq. 5.2)";
  parameter Boolean with_I = true "Integral action (false: PD)";
  parameter Boolean with_D = true "Derivative action (false: PI)";

  input Real d(unit = "N.m", start = 0) "Disturbance torque at the pivot (0 unless driven)";

  ShimmyPulse gear(V = V, c = c, k = k) "Gear with the lateral-shift pulse (10 mm, 10 ms at 0.05 s)";
  ShimmyControl.PIDLowPass pid(kp = kp, Ti = Ti, Td = Td, T_f = T_f, with_I = with_I, with_D = with_D)
    "Yaw-angle controller";
  SI.Torque u "Controller torque on the pivot";
  SI.Angle psi "Yaw angle of the wheel (gear.inertia.phi)";

equation
  psi = gear.inertia.phi;
  pid.e = 0 - psi;
  u = pid.u;
  gear.u = u + d;

  annotation (
    experiment(StopTime = 0.5, Interval = 2.5e-4, Tolerance = 1e-6),
    Documentation(info = "<html>
<pre>
  gear:        ShimmyPulse (psi, omega, tyre y; pulse of lateral shift)
  controller:  T_f der(u) + u = kp (e + x_i/Ti + Td der(e)),  e = -psi,  der(x_i) = e
  gear.u = u + d
</pre>
<p>Variants: <code>--param with_I=false</code> (PD), <code>--param with_D=false</code> (PI),
<code>--param T_f=1e-5</code> (practically no filter). <code>oleo linearize ShimmyPid.mo
--inputs d --outputs psi</code> gives the closed loop's disturbance response (Fig. 5.5).</p>
</html>"));
end ShimmyPid;

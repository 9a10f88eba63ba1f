model ShimmyLqr
  "Closed loop of thesis section 5.2: the pulse-disturbed Somieski gear (ShimmyPulse) with LQR state feedback u = -K x on the steering torque"

  // K comes from `oleo lqr` on the open loop's linearisation at rest (V = 100 m/s,
  // c = -1e5 N.m/rad; Q = q I, R = 1 as in the thesis). The default below is q = 1000:
  //   oleo linearize models/ShimmyPulse.mo --param c=-1e5 --out lin.json
  //   oleo lqr lin.json --q 1000 --r 1 --out k.json --param-file k.txt --param-name K
  //   oleo simulate models/ShimmyLqr.mo --params k.txt --out lqr.csv
  // The columns of K follow the linearisation's states, in its order:
  //   x = (damper.phi_rel = psi [rad], tyre.y [m], damper.w_rel = omega [rad/s]).
  // scripts/reproduce-thesis recomputes K for each q, so this default only has to be a
  // sensible gain; tests/shimmy_study.rs checks the order of the states.

  import SI = Oleo.Units;

  parameter SI.Velocity V = 100 "Taxiing velocity";
  parameter SI.RotationalSpringConstant c(max = 0) = -1e5 "Torsion link spring rate, Somieski's sign (the study's value)";
  parameter SI.RotationalDampingConstant k(max = 0) = -40 "Torsion link damping, Somieski's sign";
  parameter Real K[1, 3] = [1995.63285415321, -6652.096156001091, 39.85032227863451]
    "LQR gain (oleo lqr, q = 1000, r = 1); columns: psi [N.m/rad], tyre.y [N.m/m], omega [N.m.s/rad]";

  input Real d(unit = "N.m", start = 0) "Disturbance torque at the pivot (0 unless driven)";

  ShimmyPulse gear(V = V, c = c, k = k) "Gear with the lateral-shift pulse (10 mm, 10 ms at 0.05 s)";
  Oleo.Blocks.Continuous.StateFeedback lqr(K = K) "u = -K x";
  SI.Torque u "Controller torque on the pivot";
  SI.Angle psi "Yaw angle of the wheel (gear.inertia.phi)";

equation
  lqr.x[1] = gear.damper.phi_rel;
  lqr.x[2] = gear.tyre.y;
  lqr.x[3] = gear.damper.w_rel;
  u = lqr.y[1];
  gear.u = u + d;
  psi = gear.inertia.phi;

  annotation (
    experiment(StopTime = 0.5, Interval = 2.5e-4, Tolerance = 1e-6),
    Documentation(info = "<html>
<pre>
  gear:        ShimmyPulse (psi, omega, tyre y; pulse of lateral shift)
  controller:  u = -K x,   x = (psi, y, omega) in the order of the linearisation's states
  gear.u = u + d
</pre>
<p>The state y is the tyre's lateral deflection against the track, which a real gear does
not measure; the thesis's LQR uses the full state too (an observer would be the next step).
<code>oleo linearize ShimmyLqr.mo --inputs d --outputs psi</code> gives the closed loop's
disturbance response (Fig. 5.5).</p>
</html>"));
end ShimmyLqr;

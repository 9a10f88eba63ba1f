model ShimmyPulse
  "Somieski's gear (ShimmyStringTyre) disturbed as in thesis section 2.4: a rectangular pulse of lateral shift of the ground track under the tyre, from rest"

  // The thesis disturbs its Dymola model with 'a pulse lateral shift of tyre' (section 2.4,
  // Fig. 2.7) and gives no size. Here the ground track under the leading contact point is
  // shifted sideways by `shift` for `pulse_width` seconds (Oleo.Tyres: use_lateral_shift):
  // the tyre's deflection, and with it the slip alpha = (y + y_shift)/sigma, jumps by
  // shift at the start and back at the end; the relaxation (sigma/V = 3 ms at 100 m/s)
  // smooths the force. The gear starts at rest (y_0 = 0), so everything that follows is
  // the response to the pulse. The input u (steering torque) stays free for controllers.
  //
  // Balance: that of ShimmyStringTyre plus the pulse source and the tyre's input.

  import SI = Oleo.Units;
  extends ShimmyStringTyre(tyre(use_lateral_shift = true), y_0 = 0);

  parameter SI.Length shift = 0.01 "Lateral shift of the ground track during the pulse (10 mm: 1.9 deg of slip)";
  parameter SI.Time pulse_start = 0.05 "Start of the pulse";
  parameter SI.Time pulse_width = 0.01 "Duration of the pulse";

  Oleo.Blocks.Sources.Pulse pulse(
    amplitude = shift,
    width = 50,
    period = 2*pulse_width,
    nperiod = 1,
    startTime = pulse_start) "Lateral shift y_shift(t): shift from pulse_start for pulse_width, else 0";

equation
  connect(pulse.y, tyre.lateral_shift);

  annotation (
    experiment(StopTime = 1, Interval = 5e-4, Tolerance = 1e-6),
    Documentation(info = "<html>
<p>The gear of <code>ShimmyStringTyre</code> (Somieski; psi = <code>inertia.phi</code>)
with the string tyre's leading contact point on a ground track shifted sideways by
y_shift(t):</p>
<pre>
  I_z der(omega) = c psi + k omega + (M_z - e F_y) + (kappa/V) omega + u
  der(y) + (V/sigma) (y + y_shift) = V psi + (e - a) omega,   alpha = (y + y_shift)/sigma
  y_shift = shift   for pulse_start &lt;= t &lt; pulse_start + pulse_width,   else 0
</pre>
<p>Defaults: a 10 mm pulse of 10 ms at t = 0.05 s from rest; Table 2.1's gear
(c = -1e4 N.m/rad, k = -40 N.m.s/rad, V = 100 m/s). The thesis's Fig. 2.7 (50, 100 and
250 m/s) needs c = -1e5: <code>--param c=-1e5 --param V=50</code>. Inside the unstable range
the pulse grows into the limit cycle; outside it dies away.</p>
</html>"));
end ShimmyPulse;

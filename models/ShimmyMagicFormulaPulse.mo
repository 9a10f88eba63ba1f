model ShimmyMagicFormulaPulse
  "The Magic Formula gear (ShimmyMagicFormula) disturbed like ShimmyPulse: a rectangular pulse of lateral shift of the ground track, from rest (the tyre comparison of thesis section 4.1)"

  // Same disturbance as ShimmyPulse (see there): the slip alpha = alpha_s + y_shift/sigma
  // jumps by shift/sigma during the pulse. Linearised at rest the two gears are the same
  // (the Magic Formula's defaults match Table 2.1 at small slip); they differ in the
  // large-slip laws, so in the limit cycle.

  import SI = Oleo.Units;
  extends ShimmyMagicFormula(tyre(use_lateral_shift = true), y_0 = 0);

  parameter SI.Length shift = 0.01 "Lateral shift of the ground track during the pulse";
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
<pre>
  I_z der(omega) = c psi + k omega + (M_z - e F_y) + (kappa/V) omega + u
  sigma/V der(alpha_s) + alpha = psi + (e - a) omega/V,   alpha = alpha_s + y_shift/sigma
  F_y, M_z: Magic Formula of alpha (Oleo.Tyres.MagicFormulaTyre)
</pre>
<p>Defaults as ShimmyMagicFormula (Table 2.1, c = -1e4) with a 10 mm, 10 ms pulse at
0.05 s from rest.</p>
</html>"));
end ShimmyMagicFormulaPulse;

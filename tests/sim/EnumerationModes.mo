// An enumeration-valued mode that switches at t = 0.5 and selects the decay rate
// from an array indexed by the enumeration (an index known only while simulating): x' = -rate[mode] x, x(0) = 1, so
// x = exp(-t) before the switch and exp(-0.5 - 4 (t - 0.5)) after it.
model EnumerationModes
  type Mode = enumeration(slow "rate 1", fast "rate 4", stopped "rate 0");
  parameter Real rate[Mode] = {1, 4, 0};
  parameter Mode first = Mode.slow;
  Mode mode = if time < 0.5 then first else Mode.fast;
  Integer code = Integer(mode);
  Real x(start = 1, fixed = true);
equation
  der(x) = -rate[mode] * x;
  annotation(experiment(StopTime = 1, Tolerance = 1e-9));
end EnumerationModes;

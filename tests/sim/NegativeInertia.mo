model NegativeInertia
  "J der(v) = -c x with J = -1 (no min declared): x = cosh(10 t), v = 10 sinh(10 t) grow until |v| passes --max-abs (1e15) at t = asinh(1e14)/10 = 3.3008"
  parameter Real J = -1;
  parameter Real c = 100;
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
equation
  der(x) = v;
  J*der(v) = -c*x;
  annotation(experiment(StopTime = 5, Interval = 0.05, Tolerance = 1e-8));
end NegativeInertia;

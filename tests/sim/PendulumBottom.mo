model PendulumBottom "Cartesian pendulum (index 3) started at the bottom with y = -L fixed and vx = 1 m/s fixed: the position constraint's gradient in x, 2 x, vanishes there, so the initial system is singular; the start is consistent"
  parameter Real L = 1 "length [m]";
  parameter Real m = 1 "mass [kg]";
  parameter Real g = 9.81 "gravity [m/s2]";
  Real x(start = 0) "horizontal position [m]";
  Real y(start = -L, fixed = true) "vertical position [m]";
  Real vx(start = 1, fixed = true) "horizontal velocity [m/s]";
  Real vy(start = 0) "vertical velocity [m/s]";
  Real F "rod force per unit length [N/m]";
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -F * x / L;
  m * der(vy) = -F * y / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
  annotation(experiment(StopTime = 5, Interval = 0.01, Tolerance = 1e-8));
end PendulumBottom;

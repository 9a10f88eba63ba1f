model PendulumHorizontal "Cartesian pendulum (index 3) released from the horizontal: x = L fixed, y = 0, vy = 0 fixed. A consistent start where the constraint's gradient in y, 2 y, vanishes: the initial system is singular"
  parameter Real L = 1 "length [m]";
  parameter Real m = 1 "mass [kg]";
  parameter Real g = 9.81 "gravity [m/s2]";
  Real x(start = L, fixed = true) "horizontal position [m]";
  Real y(start = 0) "vertical position [m]";
  Real vx(start = 0) "horizontal velocity [m/s]";
  Real vy(start = 0, fixed = true) "vertical velocity [m/s]";
  Real F "rod force per unit length [N/m]";
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -F * x / L;
  m * der(vy) = -F * y / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
  annotation(experiment(StopTime = 5, Interval = 0.01, Tolerance = 1e-8));
end PendulumHorizontal;

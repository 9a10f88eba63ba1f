// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 14:31
// message: singular at the current point
// message: dependent (residual
// message: x = 1.2 (fixed start)
// message: x ^ 2 + y ^ 2 = L ^ 2;
// what: a pendulum started at x = 1.2 L (fixed), beyond its length: the initial system is singular at y = 0 and has no solution; the least-squares fallback cannot satisfy it, and the conflict is named at the user's `fixed = true`
model M
  parameter Real L = 1;
  parameter Real m = 1;
  parameter Real g = 9.81;
  Real x(start = 1.2, fixed = true);
  Real y(start = 0);
  Real vx(start = 0);
  Real vy(start = 0, fixed = true);
  Real F;
equation
  der(x) = vx;
  der(y) = vy;
  m * der(vx) = -F * x / L;
  m * der(vy) = -F * y / L - m * g;
  x ^ 2 + y ^ 2 = L ^ 2;
end M;

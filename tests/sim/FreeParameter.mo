model FreeParameter "p (fixed = false) is found at initialisation from an initial equation, q bound to it follows, r is set by an initial algorithm; all constant afterwards"
  parameter Real p(fixed = false, start = 1);
  parameter Real q = 2 * p;
  parameter Real r(fixed = false);
  Real x(start = 2, fixed = true);
  Real z(start = 1, fixed = true);
initial equation
  p = 2 * x;
initial algorithm
  r := q + 1;
equation
  der(x) = -p * x;
  der(z) = -r * z;
end FreeParameter;

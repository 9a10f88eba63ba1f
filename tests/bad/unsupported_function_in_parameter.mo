// oleo: check $FILE
// exit: 1
// code: E005
// at: 14:22
// message: not supported yet: a call of the function `M.f`
// what: a user function needed while flattening: E005 (exit 1), not a numerical failure (it was E301, exit 2)
model M
  function f
    input Real u;
    output Real y;
  algorithm
    y := 2*u;
  end f;
  parameter Real p = f(2);
  Real x(start = 1, fixed = true);
equation
  der(x) = -p*x;
end M;

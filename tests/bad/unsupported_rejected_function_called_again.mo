// oleo: check $FILE
// exit: 1
// code: E005
// at: 11:5
// message: not supported yet: external functions
// what: a rejected function called three times: one error, no `takes 0 argument(s)` follow-ons (checked without them in tests/front_end.rs)
model M
  function f
    input Real u;
    output Real y;
    external "C" y = sin(u);
  end f;
  Real x(start = 1, fixed = true);
  Real a, b;
equation
  der(x) = -f(x);
  a = f(x) + 1;
  b = f(2*x);
end M;

// oleo: check $FILE
// exit: 1
// code: E207
// at: 9:22
// message: depends on the input `u`
// what: a parameter bound to a top-level input
model M
  input Real u;
  parameter Real p = 2*u;
  Real x(start = 0, fixed = true);
equation
  der(x) = p;
end M;

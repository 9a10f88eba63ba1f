// oleo: check $FILE
// exit: 1
// code: E005
// at: 10:3
// message: not supported yet
// what: an external (C) function
function f
  input Real u;
  output Real y;
  external "C" y = cfun(u);
end f;
model M
  Real x;
equation
  x = f(1);
end M;

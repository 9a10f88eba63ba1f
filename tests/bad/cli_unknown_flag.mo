// oleo: check $FILE --stopp 3
// exit: 1
// code: none
// at: none
// message: unexpected argument
// what: an unknown flag (clap's own error)
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;

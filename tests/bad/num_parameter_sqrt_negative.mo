// oleo: check $FILE --param a=-4
// exit: 2
// code: E301
// at: 8:22
// what: sqrt of a negative parameter (made negative by --param)
model M
  parameter Real a = 4;
  parameter Real r = sqrt(a);
  Real x;
equation
  x = r;
end M;

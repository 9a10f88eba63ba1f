// oleo: check $FILE
// exit: 1
// code: E105
// at: 7:25
// what: two parameters bound to each other
model M
  parameter Integer n = m;
  parameter Integer m = n;
  Real x;
equation
  x = n;
end M;

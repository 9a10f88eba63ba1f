// oleo: check $FILE
// exit: 1
// code: E206
// at: 9:8
// message: `y`
// what: a declared variable used nowhere: it is named
model M
  Real x;
  Real y;
equation
  x = 1;
end M;

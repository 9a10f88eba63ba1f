// oleo: check $FILE
// exit: 1
// code: E212
// at: 14:3
// message: structurally singular
// what: balanced counts, but z has two equations and x, y share one
model M
  Real x;
  Real y;
  Real z;
equation
  x + y = 1;
  z = time;
  z = 2*time;
end M;

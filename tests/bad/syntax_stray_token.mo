// oleo: check $FILE
// exit: 1
// code: E001
// at: 7:11
// what: a stray `)` between declarations
model M
  Real x; ) Real y;
equation
  x = 1;
  y = 2;
end M;

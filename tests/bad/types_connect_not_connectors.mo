// oleo: check $FILE
// exit: 1
// code: E208
// at: 11:11
// what: connect() of plain variables
model M
  Real a;
  Real b;
equation
  a = 1;
  connect(a, b);
end M;

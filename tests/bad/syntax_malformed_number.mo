// oleo: check $FILE
// exit: 1
// code: E001
// at: 9:10
// what: an exponent without digits
model M
  Real x;
equation
  x = 1.5e;
end M;

// oleo: check $FILE
// exit: 1
// code: E001
// at: 10:1
// what: the class never ends: end of file where `end M;` was expected
model M
  Real x;
equation
  x = 1;

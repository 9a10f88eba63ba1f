// oleo: check $FILE
// exit: 1
// code: E205
// at: 12:3
// message: 1 equation(s) too many
// message: surplus candidate: x = 2;
// what: two equations for one unknown: the surplus one is named
model M
  Real x;
equation
  x = 1;
  x = 2;
end M;

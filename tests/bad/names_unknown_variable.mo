// oleo: check $FILE
// exit: 1
// code: E102
// at: 10:7
// message: unknown name `yy`
// what: a use of an undeclared variable
model M
  Real x;
equation
  x = yy + 1;
end M;

// oleo: check $FILE
// exit: 1
// code: E001
// at: 7:8
// what: a reserved word used as a variable name
model M
  Real equation;
equation
  x = 1;
end M;

// oleo: check $FILE
// exit: 1
// code: E001
// at: 9:3
// what: a block comment without `*/`
model M
  Real x;
equation
  /* the comment never ends
  x = 1;
end M;

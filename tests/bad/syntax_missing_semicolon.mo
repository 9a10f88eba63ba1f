// oleo: check $FILE
// exit: 1
// code: E001
// at: 8:1
// what: a declaration without its `;`: `equation` is unexpected
model M
  Real x
equation
  x = 1;
end M;

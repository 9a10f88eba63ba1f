// oleo: check $FILE
// exit: 1
// code: E001
// at: 9:17
// what: one `(` never closed; the `;` is where `)` was expected
model M
  Real x;
equation
  x = (1 + (2*3);
end M;

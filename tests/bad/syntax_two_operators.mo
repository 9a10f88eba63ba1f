// oleo: check $FILE
// exit: 1
// code: E001
// at: 9:11
// what: two binary operators in a row
model M
  Real x;
equation
  x = 2 * * 3;
end M;

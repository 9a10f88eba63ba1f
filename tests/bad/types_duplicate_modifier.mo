// oleo: check $FILE
// exit: 1
// code: E203
// at: 13:14
// what: the same element modified twice
model R
  parameter Real R = 1;
  Real v;
equation
  v = R;
end R;
model M
  R r(R = 1, R = 2);
end M;

// oleo: check $FILE
// exit: 1
// code: E202
// at: 14:7
// message: did you mean `R`?
// what: a modifier for an element that does not exist
model R
  parameter Real R = 1;
  Real v;
equation
  v = R;
end R;
model M
  R r(Rr = 10);
end M;

// oleo: check $FILE
// exit: 1
// code: E005
// at: 14:7
// message: not supported yet
// what: `redeclare` in a modifier
model R
  replaceable parameter Real k = 1;
  Real x;
equation
  x = k;
end R;
model M
  R r(redeclare parameter Real k = 2);
end M;

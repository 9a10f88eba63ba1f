// oleo: check $FILE
// exit: 1
// code: E005
// at: 8:3
// message: not supported yet
// what: `inner`/`outer`
model M
  inner Real g = 9.81;
  Real x;
equation
  x = g;
end M;

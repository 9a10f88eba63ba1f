// oleo: check $FILE
// exit: 1
// code: E005
// at: 8:8
// message: not supported yet
// what: enumeration types: `not supported yet`
model M
  type Gear = enumeration(up, down);
  Gear g = Gear.up;
  Real x;
equation
  x = if g == Gear.up then 1 else 0;
end M;

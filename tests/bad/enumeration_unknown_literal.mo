// oleo: check $FILE
// exit: 1
// code: E102
// at: 9:12
// message: has no literal `sideways`
// what: an enumeration literal that the type does not have, with the literals named
model M
  type Gear = enumeration(up, down);
  Gear g = Gear.sideways;
  Real x;
equation
  x = if g == Gear.up then 1 else 0;
end M;

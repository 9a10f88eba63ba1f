// oleo: check $FILE
// exit: 1
// code: E201
// at: 12:6
// message: an `if` condition must be a Boolean, but this is an Integer
// what: an Integer used as an `if` condition (spec 11.2.6): a type error, not a test for zero
model M
  parameter Integer i = 1;
  Real x;
  Real y;
algorithm
  if i then
    x := 3.0;
  else
    x := 0;
  end if;
equation
  y = x;
end M;

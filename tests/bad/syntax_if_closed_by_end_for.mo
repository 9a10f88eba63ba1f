// oleo: check $FILE
// exit: 1
// code: E001
// at: 12:7
// what: an `if` equation closed by `end for`
model M
  Real x;
equation
  if time > 1 then
    x = 1;
  else x = 2;
  end for;
end M;

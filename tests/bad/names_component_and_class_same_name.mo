// oleo: check $FILE
// exit: 1
// code: E104
// at: 8:8
// message: `gear` is declared both as a component and as a class
// what: a component and a nested class cannot share a name (spec 4.2)
model SameName
  Real gear = 1;
  model gear
  end gear;
end SameName;

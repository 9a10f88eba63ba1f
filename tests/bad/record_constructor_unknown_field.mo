// oleo: check $FILE
// exit: 1
// code: E210
// at: 12:27
// message: has no field `d`
// what: a record constructor naming a field the record does not have
model M
  record Data
    Real a = 1;
    Real b = 2;
  end Data;
  parameter Data r = Data(d = 3);
end M;

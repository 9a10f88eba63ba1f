// oleo: check $FILE
// exit: 1
// code: E208
// at: 11:3
// message: a record cannot have an equation section
// what: records hold data only (spec 4.7): an equation section in a record is an error
model RecordEquations
  record Pair
    Real a;
    Real b;
  equation
    a = b;
  end Pair;
  Pair p(a = 1);
end RecordEquations;

// oleo: check $FILE
// exit: 1
// code: E101
// at: 8:3
// what: a class used through an import of a package that does not exist
model M
  import Nowhere.Thing;
  Thing t;
end M;

// oleo: check $FILE --lib $DIR/libs
// exit: 1
// code: E107
// at: $DIR/libs/WrongWithin/Thing.mo:1:8
// what: a library file whose `within` does not match its folder
model M
  WrongWithin.Thing t;
end M;

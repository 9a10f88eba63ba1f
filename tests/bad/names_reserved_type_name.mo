// oleo: check $FILE
// exit: 1
// code: E208
// at: 8:11
// message: `Boolean` is a predefined type and cannot be the name of a component
// what: the predefined type names are reserved (spec 4.8)
model ReservedName
  Integer Boolean = 1;
end ReservedName;

// oleo: check $FILE
// exit: 1
// code: E003
// at: 10:5
// what: the name after `end` is not the class's own
model Spring
  Real x;
equation
  x = 1;
end Sprung;

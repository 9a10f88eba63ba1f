// oleo: check $FILE
// exit: 1
// code: E208
// at: 14:30
// message: is not replaceable
// what: a redeclaration of a class declared without `replaceable`
model M
  package P1 constant Real c = 1; end P1;
  package P2 constant Real c = 2; end P2;
  model Holder
    package P = P1;
    Real x = P.c;
  end Holder;
  Holder h(redeclare package P = P2);
end M;

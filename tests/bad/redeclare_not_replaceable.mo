// oleo: check $FILE
// exit: 1
// code: E208
// at: 17:12
// message: is not replaceable
// what: a redeclaration of a component declared without `replaceable`
model M
  block A
    output Real y = 1;
  end A;
  block B
    output Real y = 2;
  end B;
  model Holder
    A a;
  end Holder;
  Holder h(redeclare B a);
end M;

// oleo: check $FILE
// exit: 1
// code: E208
// at: 14:30
// message: `gain` is public but redeclared as protected
// what: a redeclaration keeps the visibility of the element it replaces (spec 7.3.3)
model RedeclareHidden
  model Base
    replaceable parameter Real gain = 1;
  end Base;
  model Derived
    extends Base;
  protected
    redeclare parameter Real gain = 2;
  end Derived;
  Derived d;
end RedeclareHidden;

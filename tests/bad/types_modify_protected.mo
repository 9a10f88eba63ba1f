// oleo: check $FILE
// exit: 1
// code: E208
// at: 13:15
// message: `r` is protected in `ModifyHidden.Wheel` and cannot be modified from outside it
// what: a protected element can only be modified in an extends clause (spec 4.1), not by a component modifier
model ModifyHidden
  model Wheel
    Real w = 1;
  protected
    parameter Real r = 0.3;
  end Wheel;
  Wheel front(r = 0.4);
end ModifyHidden;

// oleo: check $FILE
// exit: 1
// code: E208
// at: 14:12
// message: `law` is a partial function and cannot be called
// what: a partial function cannot be called (spec 12.2)
model CallPartial
  partial function law
    input Real u;
    output Real y;
  algorithm
    y := u;
  end law;
  Real z = law(2);
end CallPartial;

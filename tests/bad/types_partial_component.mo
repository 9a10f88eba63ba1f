// oleo: check $FILE
// exit: 1
// code: E208
// at: 12:3
// message: `Shape` is partial and cannot be instantiated as `s`
// what: a component cannot be of a partial class (spec 4.7)
model PartialPart
  partial model Shape
    Real area;
  end Shape;
  Real y = 1;
  Shape s;
end PartialPart;

// oleo: check $FILE
// exit: 1
// code: E208
// at: 13:13
// message: `Triple` is defined with array dimensions
// what: a short class with array dimensions can only be extended alone (spec 4.5.2)
model ExtendArrayClass
  model Cell
    Real u = 1;
  end Cell;
  model Triple = Cell[3];
  model Grid
    extends Triple;
    Real extra = 2;
  end Grid;
  Grid g;
end ExtendArrayClass;

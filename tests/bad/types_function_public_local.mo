// oleo: check $FILE
// exit: 1
// code: E208
// at: 11:10
// message: `tmp` is a public element of the function `twice` but neither input nor output
// what: a function's public components are its inputs and outputs (spec 12.2)
model PublicLocal
  function twice
    input Real u;
    output Real y;
    Real tmp;
  algorithm
    tmp := 2*u;
    y := tmp;
  end twice;
  Real z = twice(2);
end PublicLocal;

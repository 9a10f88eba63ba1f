// oleo: check $FILE --model Pkg.Missing
// exit: 1
// code: E106
// at: none
// message: Missing
// what: `--model` names a class that does not exist
package Pkg
  model A
    Real x;
  equation
    x = 1;
  end A;
end Pkg;

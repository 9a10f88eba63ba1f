// oleo: check $FILE --model Pkg
// exit: 1
// code: E106
// at: none
// what: `--model` names a package
package Pkg
  model A
    Real x;
  equation
    x = 1;
  end A;
end Pkg;

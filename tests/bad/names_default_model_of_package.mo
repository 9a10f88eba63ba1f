// oleo: check $FILE
// exit: 1
// code: E206
// at: 15:10
// message: `y`
// what: without --model a package file stands for its last model, never a class nested in a model (here in a partial one after it)
package P
  model Part
    Real z;
  equation
    z = 1;
  end Part;

  model Main
    Real y;
    Part p;
  end Main;

  partial model Base
    model Inner
      Real q;
    equation
      q = 1;
    end Inner;
  end Base;
end P;

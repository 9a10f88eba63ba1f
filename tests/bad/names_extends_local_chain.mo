// oleo: check $FILE
// exit: 1
// code: E102
// at: 23:13
// message: unknown name `zz`
// what: a model extending a local class that extends two outer classes: each lookup went round A's inherited classes again at every level (exponential, it never finished); now each class's bases are resolved once
model C
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
end C;

model D
  Real y;
end D;

model A
  extends B;
  model B
    extends C;
    extends D;
  equation
    y = x + zz;
  end B;
end A;

// oleo: check $FILE
// exit: 1
// code: E207
// at: 9:21
// message: constant `n` is bound to `k`, which depends on the parameter `k`
// what: a constant's binding may use only constants (spec 3.8.1)
model ConstantFromParameter
  parameter Real k = 2;
  constant Real n = k;
  Real y = n;
end ConstantFromParameter;

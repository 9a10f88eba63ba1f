// oleo: check $FILE
// exit: 1
// code: E207
// at: 9:54
// message: parameter `j.J` is bound to `1 + w`, which depends on the variable `w`
// what: a library parameter modified with a variable: the error is at the user's modifier, not the library declaration
model M
  Real w(start = 0, fixed = true);
  Oleo.Mechanics.Rotational.Components.Inertia j(J = 1 + w);
  Oleo.Mechanics.Rotational.Components.Fixed f;
equation
  der(w) = -w;
  connect(f.flange, j.flange_a);
end M;

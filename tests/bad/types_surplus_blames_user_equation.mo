// oleo: check $FILE
// exit: 1
// code: E205
// at: 16:3
// message: surplus candidate: j.flange_a.phi = 0;
// message: it determines the same unknowns as:
// what: an inertia tied to a Fixed and also given an angle by the user: the user's (latest) equation is the redundant one, not the `connect` line (which was blamed) nor a library equation
model M
  Real x, y;
  Oleo.Mechanics.Rotational.Components.Inertia j(J = 2);
  Oleo.Mechanics.Rotational.Components.Fixed f;
equation
  connect(f.flange, j.flange_a);
  x = j.phi;
  y = x;
  j.flange_a.phi = 0;
end M;

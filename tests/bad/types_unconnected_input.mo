// oleo: check $FILE
// exit: 1
// code: E206
// at: 12:44
// message: input `t.tau` is not connected
// message: connect it to a signal
// message: t(tau = ...)
// warning: W201 12:44
// what: a torque source whose input is left open: named as such (it was reported as `j.flange_a.phi` not determined), at the component's declaration
model M
  Oleo.Mechanics.Rotational.Components.Inertia j(J = 2);
  Oleo.Mechanics.Rotational.Sources.Torque t;
equation
  connect(t.flange, j.flange_a);
end M;

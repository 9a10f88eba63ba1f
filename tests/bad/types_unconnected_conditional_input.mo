// oleo: check $FILE
// exit: 1
// code: E206
// at: 11:25
// message: input `tyre.lateral_shift` is not connected
// what: a tyre with its optional lateral-shift input enabled but not connected: the public input is named, not the protected one it feeds
model M
  Oleo.Mechanics.Rotational.Components.Fixed fixed;
  Oleo.Mechanics.Rotational.Components.Spring spring(c = 1e4);
  Oleo.Mechanics.Rotational.Components.Inertia inertia(J = 1, phi(start = 0.01, fixed = true), w(start = 0, fixed = true));
  Oleo.Tyres.StringTyre tyre(V = 50, use_lateral_shift = true);
equation
  connect(fixed.flange, spring.flange_a);
  connect(spring.flange_b, inertia.flange_a);
  connect(inertia.flange_b, tyre.flange_a);
end M;

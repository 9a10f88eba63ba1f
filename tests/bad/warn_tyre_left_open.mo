// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W201 12:48
// warning: W201 13:25
// message: connector `tyre.flange_a` is connected to nothing: its flow `tau` is zero there
// what: a shimmy gear whose tyre is not connected to the wheel: balanced, warned; the tyre's disabled lateral-shift input is not warned about
model M
  Oleo.Mechanics.Rotational.Components.Fixed fixed;
  Oleo.Mechanics.Rotational.Components.Spring spring(c = 1e4);
  Oleo.Mechanics.Rotational.Components.Inertia inertia(J = 1, phi(start = 0.01, fixed = true), w(start = 0, fixed = true));
  Oleo.Tyres.StringTyre tyre(V = 50);
equation
  connect(fixed.flange, spring.flange_a);
  connect(spring.flange_b, inertia.flange_a);
end M;

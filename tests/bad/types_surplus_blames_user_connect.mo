// oleo: check $FILE
// exit: 1
// code: E212
// at: 13:3
// message: redundant or conflicting: f1.flange.phi = j.flange_b.phi;
// what: a rigid inertia fixed at both ends (balanced counts, one angle over-determined): of the competing equations (two connects, two library ones) the later `connect` line is blamed, never a library file
model M
  Oleo.Mechanics.Rotational.Components.Inertia j(J = 2);
  Oleo.Mechanics.Rotational.Components.Fixed f0;
  Oleo.Mechanics.Rotational.Components.Fixed f1;
equation
  connect(f0.flange, j.flange_a);
  connect(f1.flange, j.flange_b);
end M;

// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 0
// code: none
// at: none
// warning: W203 10:38
// warning: W202 10:55
// what: two rigidly coupled library inertias with the same fixed start angle (set in the user's modifiers): the redundant one is dropped with W203 at the user's modifier; the velocity is taken from its start value (W202, at the user's modifier too)
model M
  import Oleo.Mechanics.Rotational.Components.Inertia;
  Inertia a(phi(start = 0.5, fixed = true), w(start = 2));
  Inertia b(phi(start = 0.5, fixed = true));
equation
  connect(a.flange_b, b.flange_a);
end M;

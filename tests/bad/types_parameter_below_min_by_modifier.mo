// oleo: check $FILE
// exit: 1
// code: E213
// at: 12:64
// message: parameter `inertia.J` = -1 is below its minimum 0
// message: Inertia.mo
// what: a modifier gives the library's Inertia a negative J (Oleo.Units.Inertia has min = 0): the error is at the user's modifier
model M
  import Oleo.Mechanics.Rotational.Components;
  Components.Fixed fixed;
  Components.Spring spring(c = 100);
  Components.Inertia inertia(phi(start = 1, fixed = true), J = -1);
equation
  connect(fixed.flange, spring.flange_a);
  connect(spring.flange_b, inertia.flange_a);
end M;

// Replaceable components and classes, redeclared in modifiers, in extends clauses and in
// a class body (spec 7.3). Every signal is a closed form of time (see tests/language.rs).
package Redeclarations
  partial block Source "y = f(t)"
    parameter Real offset = 0;
    output Real y;
  end Source;

  block Constant "y = offset + k"
    extends Source;
    parameter Real k = 1;
  equation
    y = offset + k;
  end Constant;

  block Ramp "y = offset + rate t"
    extends Source;
    parameter Real rate = 1;
  equation
    y = offset + rate * time;
  end Ramp;

  package Gains "package constant and function of the default class"
    constant Real c = 1;
    function f
      input Real x;
      output Real y;
    algorithm
      y := x;
    end f;
  end Gains;

  package BigGains "the replacement: c = 10, f(x) = 3 x"
    constant Real c = 10;
    function f
      input Real x;
      output Real y;
    algorithm
      y := 3 * x;
    end f;
  end BigGains;

  model Holder
    // No constraining clause: the declaration's own modifier (offset = 0.5) carries over
    // to a redeclared component.
    replaceable Constant kept(offset = 0.5);
    // With one, only the constraining clause's modifier (offset = 2) does.
    replaceable Constant dropped(offset = 7) constrainedby Source(offset = 2);
    replaceable package G = Gains;
    replaceable type T = Real(unit = "m");
    T z = G.c * kept.y;
    Real w = G.f(dropped.y);
  end Holder;

  model Extended "redeclared in an extends clause and in the class body"
    extends Holder(redeclare Ramp kept(rate = 4));
    redeclare Ramp dropped(rate = 5);
  end Extended;

  model Top
    Holder plain;
    Holder swapped(
      redeclare Ramp kept(rate = 2),
      redeclare Ramp dropped,
      redeclare package G = BigGains,
      redeclare type T = Real(unit = "s"));
    Extended ext;
    annotation(experiment(StopTime = 1));
  end Top;
end Redeclarations;

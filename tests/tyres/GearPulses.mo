package GearPulses
  "Somieski's gear with the linear relaxation tyre under a pulse of lateral shift (tests/components_tyres.rs, reference tests/reference/make_tyre_pulses.py)"

  model LinearGearPulse
    "The gear of models/ShimmyMagicFormula.mo with Oleo.Tyres.LinearRelaxationTyre (C_Fa = c_Fa F_z, C_Ma = c_Ma F_z, Table 2.1) and the pulse of models/ShimmyMagicFormulaPulse.mo: 10 mm for 10 ms from 0.05 s, from rest"
    // Top view, all flanges about the vertical pivot axis:
    //   fixed --- spring (c) ---+
    //        \--- damper (k) ---+-- inertia (I_z) -- tyre (linear, relaxation length sigma)
    // Equations (psi = inertia.phi, omega = inertia.w):
    //   I_z der(omega) = c psi + k omega + (M_z - e F_y) + (kappa/V) omega
    //   sigma/V der(alpha_s) + alpha = psi + (e - a) omega/V,   alpha = alpha_s + y_shift/sigma
    //   F_y = C_Fa alpha,   M_z = C_Ma alpha,   kappa = -0.15 a^2 C_Fa
    import SI = Oleo.Units;
    parameter SI.RotationalSpringConstant c = -1e4 "Somieski's sign (M_1 = c psi)";
    parameter SI.RotationalDampingConstant k = -40 "Somieski's sign (M_2 = k der(psi))";
    Oleo.Mechanics.Rotational.Components.Fixed fixed;
    Oleo.Mechanics.Rotational.Components.Spring spring(c = -c);
    Oleo.Mechanics.Rotational.Components.Damper damper(d = -k);
    Oleo.Mechanics.Rotational.Components.Inertia inertia(
      J = 1,
      phi(start = 0, fixed = true),
      w(start = 0, fixed = true));
    Oleo.Tyres.LinearRelaxationTyre tyre(
      V = 100, e = 0.1, a = 0.1, sigma = 0.3,
      C_Fa = 180000, C_Ma = -18000, alpha_0 = 0,
      use_lateral_shift = true);
    Oleo.Blocks.Sources.Pulse pulse(
      amplitude = 0.01, width = 50, period = 0.02, nperiod = 1, startTime = 0.05)
      "Lateral shift y_shift(t) [m]";
  equation
    connect(fixed.flange, spring.flange_a);
    connect(fixed.flange, damper.flange_a);
    connect(spring.flange_b, inertia.flange_a);
    connect(damper.flange_b, inertia.flange_a);
    connect(inertia.flange_b, tyre.flange_a);
    connect(pulse.y, tyre.lateral_shift);
    annotation(experiment(StopTime = 0.3, Interval = 5e-4, Tolerance = 1e-9));
  end LinearGearPulse;
end GearPulses;

package BlocksTests
  "Test models for Oleo.Blocks: each output has a closed form, computed independently in tests/components_blocks.rs"

  model SourcesTest
    "Constant, Step, Ramp, Sine and Pulse sources side by side"
    Oleo.Blocks.Sources.Constant const(k = 2.5);
    Oleo.Blocks.Sources.Step step(height = 2, offset = -1, startTime = 0.3);
    Oleo.Blocks.Sources.Ramp ramp(height = 3, duration = 0.4, offset = 0.5, startTime = 0.2);
    Oleo.Blocks.Sources.Sine sine(amplitude = 2, f = 1.5, phase = 0.4, offset = 0.1, startTime = 0.25);
    Oleo.Blocks.Sources.Pulse pulse(amplitude = 3, width = 30, period = 0.2, nperiod = 3, offset = 1, startTime = 0.1);
    annotation(experiment(StopTime = 1, Interval = 0.001, Tolerance = 1e-10));
  end SourcesTest;

  model MathTest
    "Gain, Add, Add3, Feedback and MatrixGain on u1 = sin(2 pi t) (Sine) and u2 = t (Ramp)"
    Oleo.Blocks.Sources.Sine u1(amplitude = 1, f = 1);
    Oleo.Blocks.Sources.Ramp u2(height = 1, duration = 1);
    Oleo.Blocks.Math.Gain gain(k = -3);
    Oleo.Blocks.Math.Add add(k1 = 2, k2 = -0.5);
    Oleo.Blocks.Math.Add3 add3(k1 = 1, k2 = 2, k3 = -1);
    Oleo.Blocks.Math.Feedback feedback;
    Oleo.Blocks.Math.MatrixGain matrixGain(K = [1, 2; -3, 4]);
  equation
    connect(u1.y, gain.u);
    connect(u1.y, add.u1);
    connect(u2.y, add.u2);
    connect(u1.y, add3.u1);
    connect(u2.y, add3.u2);
    connect(gain.y, add3.u3);
    connect(u1.y, feedback.u1);
    connect(u2.y, feedback.u2);
    connect(u1.y, matrixGain.u[1]);
    connect(u2.y, matrixGain.u[2]);
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-6));
    // No states: every output is a function of time. At rtol <= 1e-8 oleo (up to aeae91f) fails at t = 0
    // (IDA_ERR_FAIL, error test on the algebraic outputs); the values do not depend on it.
  end MathTest;

  model IntegratorTest
    "Integrator (k, y_start) of a constant c: y = y_start + k c t"
    Oleo.Blocks.Sources.Constant c(k = 1.5);
    Oleo.Blocks.Continuous.Integrator integrator(k = 2, y_start = -1);
  equation
    connect(c.y, integrator.u);
    annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-10));
  end IntegratorTest;

  model FirstOrderTest
    "FirstOrder (k, T) step response from 0: y = k (1 - exp(-t/T)); a second one started in steady state stays at k u"
    Oleo.Blocks.Sources.Constant one(k = 1);
    Oleo.Blocks.Continuous.FirstOrder firstOrder(k = 2, T = 0.3, initType = Oleo.Blocks.Types.Init.InitialState, y_start = 0);
    Oleo.Blocks.Continuous.FirstOrder steady(k = 2, T = 0.3, initType = Oleo.Blocks.Types.Init.SteadyState);
  equation
    connect(one.y, firstOrder.u);
    connect(one.y, steady.u);
    annotation(experiment(StopTime = 2, Interval = 0.01, Tolerance = 1e-10));
  end FirstOrderTest;

  model DerivativeTest
    "Derivative (k, T) of a ramp a t, from x(0) = 0: y = k a (1 - exp(-t/T))"
    Oleo.Blocks.Sources.Ramp ramp(height = 3, duration = 10) "a = 0.3 per second over the test";
    Oleo.Blocks.Continuous.Derivative derivative(k = 2, T = 0.1, initType = Oleo.Blocks.Types.Init.InitialState, x_start = 0);
  equation
    connect(ramp.y, derivative.u);
    annotation(experiment(StopTime = 1, Interval = 0.005, Tolerance = 1e-10));
  end DerivativeTest;

  model PIDTest
    "PID (k, Ti, Td, Nd) on a constant error 1 from zero states: y = k (1 + t/Ti + (Td/T_D) exp(-t/T_D)), T_D = Td/Nd"
    Oleo.Blocks.Sources.Constant e(k = 1);
    Oleo.Blocks.Continuous.PID pid(k = 2, Ti = 0.5, Td = 0.2, Nd = 10, initType = Oleo.Blocks.Types.Init.InitialState);
  equation
    connect(e.y, pid.u);
    annotation(experiment(StopTime = 1, Interval = 0.005, Tolerance = 1e-10));
  end PIDTest;

  model LimPIDTest
    "LimPID in open loop: set point 1, measurement 0, from zero states; the output ramps k (1 + t/Ti) until it reaches yMax, then the anti-windup holds the integrator"
    Oleo.Blocks.Sources.Constant setPoint(k = 1);
    Oleo.Blocks.Sources.Constant measurement(k = 0);
    Oleo.Blocks.Continuous.LimPID pid(k = 2, Ti = 0.5, Td = 0.1, yMax = 5, wd = 0, Ni = 0.9, Nd = 10, initType = Oleo.Blocks.Types.Init.InitialState);
  equation
    connect(setPoint.y, pid.u_s);
    connect(measurement.y, pid.u_m);
    annotation(experiment(StopTime = 2, Interval = 0.005, Tolerance = 1e-10));
  end LimPIDTest;

  model StateFeedbackTest
    "StateFeedback y = y_op - K (x - x_op) on x = {sin(2 pi t), t}"
    Oleo.Blocks.Sources.Sine x1(amplitude = 1, f = 1);
    Oleo.Blocks.Sources.Ramp x2(height = 1, duration = 1);
    Oleo.Blocks.Continuous.StateFeedback lqr(K = [1, 2; -3, 0.5], x_op = {0.1, -0.2}, y_op = {1, 2});
  equation
    connect(x1.y, lqr.x[1]);
    connect(x2.y, lqr.x[2]);
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-6));
    // No states: every output is a function of time. At rtol <= 1e-8 oleo (up to aeae91f) fails at t = 0
    // (IDA_ERR_FAIL, error test on the algebraic outputs); the values do not depend on it.
  end StateFeedbackTest;

  model NonlinearTest
    "Limiter (events) and Saturation (smooth) on u = 2 sin(2 pi t), limits uMax = 1, uMin = -0.5"
    Oleo.Blocks.Sources.Sine u(amplitude = 2, f = 1);
    Oleo.Blocks.Nonlinear.Limiter limiter(uMax = 1, uMin = -0.5);
    Oleo.Blocks.Nonlinear.Limiter strictLimiter(uMax = 1, uMin = -0.5, strict = true)
      "the same limits without events (noEvent)";
    Oleo.Blocks.Nonlinear.Saturation saturation(uMax = 1, uMin = -0.5, delta = 0.05);
  equation
    connect(u.y, limiter.u);
    connect(u.y, strictLimiter.u);
    connect(u.y, saturation.u);
    annotation(experiment(StopTime = 1, Interval = 0.001, Tolerance = 1e-6));
    // No states: every output is a function of time. At rtol <= 1e-8 oleo (up to aeae91f) fails at t = 0
    // (IDA_ERR_FAIL, error test on the algebraic outputs); the values do not depend on it.
  end NonlinearTest;
end BlocksTests;

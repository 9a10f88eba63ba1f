within;
package FeedbackLoop "Plants closed by Oleo.Blocks.Continuous.StateFeedback (tests/cli_plot.rs)"
  model FirstOrder "der(x) = -a x + u, u = -K x: x(t) = x0 exp(-(a + K[1,1]) t)"
    parameter Real a = 1;
    parameter Real x0 = 2;
    Real x(start = x0, fixed = true);
    Oleo.Blocks.Continuous.StateFeedback lqr(K = [0]);
  equation
    lqr.x[1] = x;
    der(x) = -a*x + lqr.y[1];
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-10));
  end FirstOrder;

  model TwoStates "der(x1) = -a x1 + u, der(x2) = -b x2, u = -K [x1; x2] with K = [k1, k2]:
    x1(t) = A exp(-b t) + (1 - A) exp(-c t), c = a + k1, A = -k2/(c - b), for x1(0) = x2(0) = 1"
    parameter Real a = 1;
    parameter Real b = 2;
    Real x1(start = 1, fixed = true);
    Real x2(start = 1, fixed = true);
    Oleo.Blocks.Continuous.StateFeedback lqr(K = [0, 0]);
  equation
    lqr.x[1] = x1;
    lqr.x[2] = x2;
    der(x1) = -a*x1 + lqr.y[1];
    der(x2) = -b*x2;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-10));
  end TwoStates;

  model Plant "the open loop of FirstOrder: der(x) = -a x + u"
    parameter Real a = 1;
    input Real u;
    Real x(start = 2, fixed = true);
  equation
    der(x) = -a*x + u;
  end Plant;

  model Lead "y = (s + 2)/((s + 1)(s + 3)) u: poles -1, -3, zero -2"
    input Real u;
    output Real y;
    Real x1(start = 0, fixed = true);
    Real x2(start = 0, fixed = true);
  equation
    der(x1) = -x1 + u;
    der(x2) = -3*x2 + u;
    y = 0.5*x1 + 0.5*x2;
  end Lead;
end FeedbackLoop;

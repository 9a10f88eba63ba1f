model FunctionKinkEquation
  "The same as FunctionKink with the expression in the equation, under noEvent"
  Real x(start = 1, fixed = true);
equation
  der(x) = -noEvent(if x > 0 then x^0.5 else -(-x)^0.5);
  annotation(experiment(StopTime = 3, Interval = 0.01, Tolerance = 1e-6));
end FunctionKinkEquation;

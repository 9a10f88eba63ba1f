model FunctionKink
  "x' = -f(x) with f(u) = sign(u) sqrt(|u|) written in a function: x = (1 - t/2)^2 reaches 0 at t = 2 and stays (the relation in the function generates no event, as in the equation form FunctionKinkEquation)"
  function f
    input Real u;
    output Real y;
  algorithm
    y := if u > 0 then u^0.5 else -(-u)^0.5;
  end f;
  Real x(start = 1, fixed = true);
equation
  der(x) = -f(x);
  annotation(experiment(StopTime = 3, Interval = 0.01, Tolerance = 1e-6));
end FunctionKink;

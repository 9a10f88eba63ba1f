// Functions evaluated while flattening: an Integer input sizes the outputs (one instance
// of the function per value, branches on that value decided per instance), a parameter's
// size comes from a function call, and an algorithm assigns a tuple of outputs.
model FlattenTimeFunctions
  function triangular "The first n triangular numbers, and their sum"
    input Integer n;
    output Real[n] t "sized on its type: evaluated where declared";
    output Real total;
  algorithm
    total := 0;
    for i in 1:n loop
      t[i] := i * (i + 1) / 2;
      total := total + t[i];
    end for;
  end triangular;
  function pairs "An array of n rows only for even n: the odd branch would not index it"
    input Integer n;
    output Real p[integer(n / 2), 2];
  algorithm
    if mod(n, 2) == 1 then
      p[1, 1] := -1;
    else
      for i in 1:integer(n / 2) loop
        p[i, 1] := i;
        p[i, 2] := 2 * i;
      end for;
    end if;
  end pairs;
  function count "How many of the first k triangular numbers stay below a limit"
    input Real limit;
    input Integer k = 10;
    output Integer n;
  protected
    Real t[k];
    Real s;
  algorithm
    (t, s) := triangular(k);
    n := 0;
    for i in 1:k loop
      if t[i] < limit then
        n := n + 1;
      end if;
    end for;
  end count;
  parameter Integer n = count(12) "1, 3, 6, 10 are below 12: 4";
  parameter Real t[n] = triangular(n);
  Real x[n](each start = 1, each fixed = true);
  Real q[2, 2] = pairs(4);
  Real s;
  Real y[3];
algorithm
  (y, s) := triangular(3);
equation
  for i in 1:n loop
    der(x[i]) = -t[i] * x[i];
  end for;
  annotation(experiment(StopTime = 0.5));
end FlattenTimeFunctions;

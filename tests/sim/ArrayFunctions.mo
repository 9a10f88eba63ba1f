// Functions with inputs of unknown size (`x[:]`), outputs sized by inputs, default and
// named arguments, tuple outputs and a while loop indexing with its counter.
model ArrayFunctions
  function total
    input Real x[:];
    output Real s;
  algorithm
    s := 0;
    for i in 1:size(x, 1) loop
      s := s + x[i];
    end for;
  end total;
  function scaled
    input Real x[:];
    input Real k = 2;
    output Real y[size(x, 1)];
    output Real n;
  algorithm
    y := k * x;
    n := size(x, 1);
  end scaled;
  function lookup "while loop with a dynamic index"
    input Real table[:];
    input Real u;
    output Real y;
  protected
    Integer i = 1;
  algorithm
    while i < size(table, 1) and table[i] < u loop
      i := i + 1;
    end while;
    y := table[i];
  end lookup;
  Real a = total({1, 2, 3}) * time;
  Real b = total({1, 2, 3, 4, 5});
  Real c[3] = scaled({1, 2, 3} * time);
  Real d[2];
  Real m;
  Real e = lookup({1, 2, 3}, 2.5);
equation
  (d, m) = scaled({time, 1}, k = 3);
  annotation(experiment(StopTime = 1));
end ArrayFunctions;

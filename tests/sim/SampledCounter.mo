model SampledCounter "No continuous unknowns: a counter incremented by sample(0, 0.1)"
  discrete Integer n(start = 0, fixed = true);
equation
  when sample(0, 0.1) then
    n = pre(n) + 1;
  end when;
end SampledCounter;

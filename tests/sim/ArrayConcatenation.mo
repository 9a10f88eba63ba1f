// cat along any dimension: cat(2, A, B) joins columns, cat(1, ...) rows or vectors;
// matrix() of a vector is a column; a square matrix to an Integer power.
model ArrayConcatenation
  Real a[2, 2] = [1, 2; 3, 4] * time;
  Real b[2, 1] = [5; 6];
  Real c[2, 3] = cat(2, a, b) "[t, 2t, 5; 3t, 4t, 6]";
  Real d[3, 2] = cat(1, a, [7, 8]) "[t, 2t; 3t, 4t; 7, 8]";
  Real e[5] = cat(1, {1, 2}, {3, 4, 5});
  Real col[2, 1] = matrix({time, 2});
  Real cube[2, 2] = [1, time; 0, 1]^3 "[1, 3t; 0, 1]";
  Real none[2, 2] = [1, time; 0, 1]^0 "identity";
  annotation(experiment(StopTime = 1));
end ArrayConcatenation;

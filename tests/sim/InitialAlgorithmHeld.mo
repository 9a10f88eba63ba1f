model InitialAlgorithmHeld "A discrete variable set only by an initial algorithm holds that value for the whole run; a second assignment sees the first (statement order)"
  discrete Real T;
  discrete Real U;
  Real x(start = 1, fixed = true);
initial algorithm
  T := 3;
  U := 2 * T + 1;
  T := T + U;
equation
  der(x) = -x / T;
end InitialAlgorithmHeld;

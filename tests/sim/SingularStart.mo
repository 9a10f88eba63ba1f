model SingularStart "x_i^2 = 1 from x_i = 0: the Jacobian 2 x_i of the initial system is zero at the start values (60 unknowns, so the default path is sparse)"
  Real x[60](each start = 0);
equation
  for i in 1:60 loop
    x[i] * x[i] = 1;
  end for;
end SingularStart;

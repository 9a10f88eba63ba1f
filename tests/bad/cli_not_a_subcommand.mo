// oleo: simulat $FILE
// exit: 1
// code: none
// at: none
// message: unrecognized subcommand
// what: a misspelt subcommand (clap's own error)
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;

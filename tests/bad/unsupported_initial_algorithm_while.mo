// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 1
// code: E005
// at: 10:1
// message: `while` loops in an initial algorithm
// what: a `while` loop in an initial algorithm is refused (at the section), not ignored
model M
  discrete Real T;
  Real x(start = 1, fixed = true);
initial algorithm
  T := 1;
  while T < 4 loop
    T := 2 * T;
  end while;
equation
  der(x) = -T * x;
end M;

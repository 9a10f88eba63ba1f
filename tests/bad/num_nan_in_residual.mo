// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1
// exit: 2
// code: E303
// at: none
// csv: $OUT/r.csv
// csv-last: 0.9
// message: der(x) = -sqrt(x) - 0.1
// what: der(x) = -sqrt(x) - 0.1 drives x below 0 near t = 0.94: NaN in the residual
model M
  Real x(start = 0.5, fixed = true);
equation
  der(x) = -sqrt(x) - 0.1;
end M;

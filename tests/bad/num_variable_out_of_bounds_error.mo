// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1 --check-bounds=error
// exit: 2
// code: E306
// at: 12:8
// csv: $OUT/r.csv
// csv-last: 1
// message: `p` =
// message: below its minimum 0
// message: t = 1.0
// what: an absolute pressure declared min = 0 falls through 0 at t = 1; with --check-bounds=error the run stops there, rows up to 1.0 are kept
model M
  Real p(min = 0, start = 1, fixed = true, unit = "Pa") "absolute pressure";
equation
  der(p) = -1;
end M;

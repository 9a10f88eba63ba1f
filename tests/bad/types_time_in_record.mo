// oleo: check $FILE
// exit: 1
// code: E208
// at: 9:14
// message: `time` cannot be used in the record `Stamp`
// what: `time` is not available inside records, connectors and functions (spec 3.6.7)
model RecordClock
  record Stamp
    Real t = time;
  end Stamp;
  Stamp s;
end RecordClock;

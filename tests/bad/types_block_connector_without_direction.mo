// oleo: check $FILE
// exit: 1
// code: E208
// at: 13:9
// message: `port.v` in the connector `port` of block `b` is neither input nor output
// what: a block's public connectors need input or output on every variable (spec 4.7)
model BlockAcausalPort
  connector Pin
    Real v;
    flow Real i;
  end Pin;
  block Source
    Pin port;
  equation
    port.v = 1;
  end Source;
  Source b;
end BlockAcausalPort;

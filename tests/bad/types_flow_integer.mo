// oleo: check $FILE
// exit: 1
// code: E208
// at: 10:5
// message: `flow` needs a Real variable, but `n` is of type `Integer`
// what: flow variables are Real (spec 4.4.2.2)
model FlowCount
  connector Port
    Real v;
    flow Integer n;
  end Port;
  Port p;
end FlowCount;

// oleo: check $FILE
// exit: 1
// code: E005
// at: 16:27
// message: not supported yet
// what: `model extends X` (class extension)
package P
  model Base
    Real x;
  equation
    x = 1;
  end Base;
end P;
package Q
  extends P;
  redeclare model extends Base
    Real y;
  equation
    y = 2;
  end Base;
end Q;
model M
  Q.Base b;
end M;

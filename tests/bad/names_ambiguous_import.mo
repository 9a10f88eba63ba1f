// oleo: check $FILE
// exit: 1
// code: E103
// at: 15:3
// what: two imports of the same short name
package A
  connector Pin Real v; flow Real i; end Pin;
end A;
package B
  connector Pin Real v; flow Real i; end Pin;
end B;
model M
  import A.Pin;
  import B.Pin;
  Pin p;
equation
  p.v = 1;
end M;

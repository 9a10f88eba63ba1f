// oleo: check $FILE
// exit: 1
// code: E105
// at: 9:7
// what: A extends B extends A
model A
  extends B;
end A;
model B
  extends A;
end B;

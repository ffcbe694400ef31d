// Shared by the property wrappers: a cover is a cover() for yosys-smtbmc -c,
// or, with FORMAL_COVER = n, the assertion that cover n never happens (its
// counterexample is the cover's trace: scripts/formal.sh searches for it
// with ABC's BMC).
`ifndef RBCVR_FORMAL_VH
`define RBCVR_FORMAL_VH
`ifdef FORMAL_COVER
`define RBCVR_FCOVER(n, c) if (`FORMAL_COVER == n) assert(!(c));
`else
`define RBCVR_FCOVER(n, c) cover(c);
`endif
`endif

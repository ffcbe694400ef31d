// The compact ray window: word offset -> VU register address.
//
// A ray is one linear burst that ends at the window's last word, so the host
// starts it further in for a volume with a small rmax and skips the increment
// SRAM entries of skip codes it can never see (docs/design.md 5: s <= rmax):
//
//   offset 5*(7-s) + f, s = 7..1, f = 0..4   SRAM entry s field f -> 32 + 8s + f
//   offset 35 + f, f = 0..3                  SRAM entry 0, m*dX, m*dY, m*dZ, m*dF
//                                            (entry 0's m is always 1: the unit
//                                            writes it itself, see tail)
//   offset 39, 40, 41, 42                    id, X, Y, Z -> 8, 9, 10, 11
//   offset 43 (last)                         {1'b0, octant[2:0], N[11:0], F0[15:0]}
//                                            -> 12 (F0), then the tail writes
//                                            13 (N | octant << 12), 36 (m[0] = 1)
//                                            and 15 (START)
//
// so a ray costs 5*rmax + 9 data phases (24 for rmax = 3, 44 for rmax = 7)
// instead of the 47 register writes of hls::tb::ray_writes.
//
// The map is computed once, at elaboration, into a 64-entry table (the
// constant function below), so each output bit is a function of the six
// offset bits: three LUT levels, where the arithmetic (which entry, minus its
// base) took six on the XC3000.
module rbcvr_pci_ray_map (
  input  wire [5:0] off_i,
  output wire [6:0] vu_addr_o,
  output wire       tail_o,     // the packed last word: the tail follows it
  output wire       valid_o     // the offset lies inside the window
);
  `include "rbcvr_card_pkg.vh"
  localparam integer Fields     = VuIncFields;  // words an SRAM entry takes in the window
  localparam integer Entries    = 64;            // offsets the table covers (six bits)
  localparam integer OffEntry0 = 7 * Fields;    // first word of SRAM entry 0 (entries 7..1 before it)
  localparam integer OffId     = OffEntry0 + Fields - 1;  // entry 0 has no m word: the tail writes it
  localparam integer OffLast   = CardRayWords - 1;
  localparam integer IdMinusOff = OffId - VuAddrId;
  localparam integer IncStride = 8;             // VU registers an SRAM entry spans

  // The VU register address of offset `off`.
  /* verilator lint_off UNUSEDSIGNAL */
  // Elaboration-time arithmetic in integers; the address fits seven bits.
  function automatic [6:0] map_one(input integer off);
    integer entry, field, addr;
    begin
      if (off < OffEntry0) begin
        entry = 7 - off / Fields;
        field = off % Fields;
        addr = VuAddrIncBase + entry * IncStride + field;
      end else if (off < OffId) begin
        addr = VuAddrIncBase + (off - OffEntry0);
      end else if (off < OffLast) begin
        addr = off - IdMinusOff;
      end else begin
        addr = VuAddrF0;  // the last word (and, unused, the offsets beyond it)
      end
      map_one = addr[6:0];
    end
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  function automatic [7*Entries-1:0] map_table(input integer unused);
    integer k;
    begin
      map_table = {7*Entries{1'b0}};
      for (k = 0; k < Entries; k = k + 1) map_table[7*k +: 7] = map_one(k + unused);
    end
  endfunction

  localparam [7*Entries-1:0] Map = map_table(0);

  assign vu_addr_o = Map[7*off_i +: 7];
  assign tail_o  = off_i == OffLast[5:0];
  assign valid_o = off_i <= OffLast[5:0];
endmodule

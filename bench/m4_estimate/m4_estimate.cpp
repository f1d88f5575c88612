// Cortex-M4 core-cycle estimate of the measured navigation cycles of the cycle-cost firmware
// (firmware/cycle_cost), from a qemu-system-arm instruction trace and the instruction timings
// of the Cortex-M4 Technical Reference Manual (ARM DDI 0439, r0p1: Table 3-1, the processor's
// instruction set summary, and Table 7-1, the FPU's instruction set).
//
//   sins_m4_estimate --begin ADDR --end ADDR [options] LOG
//
// LOG is what `qemu-system-arm -icount shift=8 -d in_asm,exec,nochain -D LOG` writes (a regular
// file or a FIFO, read as it grows; "-" is standard input). ADDR are the addresses of
// sins_cost_measured_begin and sins_cost_measured_end (arm-none-eabi-nm), in hexadecimal.
//
// The trace (qemu 7.2). in_asm prints each translation block (TB) once, when it is translated:
//
//   ----------------
//   IN: symbol
//   0x000050f8:  69be       ldr      r6, [r7, #0x18]
//   0x000050fa:  f7fd fcd9  bl       #0x2ab0
//
// and exec with nochain prints every execution of a TB, before it runs, with the host address of
// the translation, which names it until the translation cache is flushed (a flushed TB is
// translated, and printed, again before it runs):
//
//   Trace 0: 0x7f079c0772c0 [00800400/000050f8/00000010/ff020200] symbol
//                            cs_base  pc       flags    cflags
//
// Under -icount two more lines say that a TB did not run to its end:
//   cpu_io_recompile: rewound execution of TB to 000050f8
//     the TB last traced stopped at a device access (here the SysTick read at 0x50f8): the
//     instructions before that address ran, the access runs again as the only instruction of a
//     TB translated with CF_LAST_IO (cflags bit 0x8000);
//   Stopped execution of TB chain before 0x7f079c076a00 [000050ec] symbol
//     the TB last traced ran no instruction (the instruction budget ran out); it runs again
//     later, possibly as a shorter translation.
// Every device access therefore ends a CF_LAST_IO TB, and the executed instructions are exactly
// those of the traced TBs less what these two lines take back, the count qemu's virtual clock,
// and with it SysTick, advances by.
//
// Regions. A measured region runs from an execution of the begin function's TB to the next
// execution of the end function's TB (not included). The firmware's counter reads are the
// region's first and last device accesses (SysTick's current value register), so the span the
// firmware counts as `whole=` is the instructions after the first access up to and including the
// last: the tool reports that span, which equals whole= exactly, and the region's marker
// overhead (region minus span: the begin function's return, the first read, and the code from the
// last read to the call of the end function), which depends on the scheme's code.
//
// Branches. Taken or not is read off the next executed TB: a branch (or other write of the PC)
// is taken when execution does not continue at the next instruction; an unconditional direct
// branch is always taken.
//
// With --firmware-output FILE (the program's standard output, `cycle ...` lines) the n-th region
// is matched to the n-th `cycle` line, its span checked against whole=, and the tool prints one
// `estimate` line per cycle line and the worst case of each scheme, its time at the clock and the
// headroom against the period.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <vector>

namespace {

// ---------------------------------------------------------------------------------------------
// The timing model.

enum Cls : std::uint8_t {
  kAlu,
  kMul,
  kDiv,
  kLoad,
  kStore,
  kLoadPair,
  kStorePair,
  kLoadMultiple,
  kStoreMultiple,
  kBranchTaken,
  kBranchNotTaken,
  kCall,
  kBranchIndirect,
  kReturnPop,
  kLoadPc,
  kTableBranch,
  kIt,
  kBarrier,
  kSystem,
  kFpAlu,
  kFpMac,
  kFpDivSqrt,
  kFpLoad,
  kFpStore,
  kFpLoadMultiple,
  kFpStoreMultiple,
  kFpMoveCore,
  kFpMoveHalf,
  kFpStatus,
  kOther,
  kClassCount
};

struct ClassInfo {
  const char* name;
  const char* cycles;
  const char* what;
  const char* reference;
};

// The text of the model, printed with the estimates. N is the number of registers transferred,
// P the pipeline refill (--refill), D the divide time (--div), I the IT time (--it).
constexpr std::array<ClassInfo, kClassCount> kClasses = {{
    {"alu", "1",
     "MOV MVN ADD ADC SUB SBC RSB ADR logic shifts CMP CMN TST TEQ CLZ REV extend "
     "bit field SSAT USAT NOP",
     "Table 3-1"},
    {"mul", "1", "MUL MLA MLS UMULL SMULL UMLAL SMLAL, DSP multiplies", "Table 3-1, 3-2"},
    {"div", "D", "SDIV UDIV (2 to 12 by the operands; D = 12, the worst case)", "Table 3-1 note a"},
    {"load", "2", "LDR LDRB LDRH LDRSB LDRSH (any addressing), LDREX", "Table 3-1"},
    {"store", "2", "STR STRB STRH, STREX", "Table 3-1"},
    {"load_pair", "1+N = 3", "LDRD", "Table 3-1, 3.3.2"},
    {"store_pair", "1+N = 3", "STRD", "Table 3-1, 3.3.2"},
    {"load_multiple", "1+N", "LDM POP without PC", "Table 3-1"},
    {"store_multiple", "1+N", "STM PUSH", "Table 3-1"},
    {"branch_taken", "1+P", "B, B<cc> CBZ CBNZ taken", "Table 3-1"},
    {"branch_not_taken", "1", "B<cc> CBZ CBNZ not taken; BL BX in an IT block, not taken",
     "Table 3-1 note c"},
    {"call", "1+P", "BL BLX", "Table 3-1"},
    {"branch_indirect", "1+P", "BX, MOV PC, ADD PC", "Table 3-1"},
    {"return_pop", "1+N+P", "POP LDM with PC", "Table 3-1"},
    {"load_pc", "2+P", "LDR PC", "Table 3-1"},
    {"table_branch", "2+P", "TBB TBH", "Table 3-1"},
    {"it", "I", "IT (I = 1; 0 when folded onto a preceding 16-bit instruction)",
     "Table 3-1 note d"},
    {"barrier", "1+B", "DSB DMB (B = 0), ISB (B = P)", "Table 3-1"},
    {"system", "2", "MRS MSR CPSID CPSIE (1 or 2)", "Table 3-1"},
    {"fp_alu", "1",
     "VADD VSUB VMUL VNMUL VNEG VABS VCMP VCMPE VCVT, VMOV immediate or float "
     "register",
     "Table 7-1"},
    {"fp_mac", "3", "VMLA VMLS VNMLA VNMLS VFMA VFMS VFNMA VFNMS", "Table 7-1"},
    {"fp_div_sqrt", "14", "VDIV VSQRT", "Table 7-1"},
    {"fp_load", "2 or 3", "VLDR .32 2, .64 3", "Table 7-1"},
    {"fp_store", "2 or 3", "VSTR .32 2, .64 3", "Table 7-1"},
    {"fp_load_multiple", "1+N or 1+2N", "VLDM VPOP, .32 1+N, .64 1+2N", "Table 7-1"},
    {"fp_store_multiple", "1+N or 1+2N", "VSTM VPUSH, .32 1+N, .64 1+2N", "Table 7-1"},
    {"fp_move_core", "2", "VMOV one float or two floats or a double to or from core registers",
     "Table 7-1"},
    {"fp_move_half", "1", "VMOV half of a double to or from a core register", "Table 7-1"},
    {"fp_status", "1", "VMRS VMSR", "Table 7-1"},
    {"other", "1", "anything else (BKPT SVC UDF, unrecognised: listed)", "-"},
}};

struct Model {
  std::uint32_t refill = 1;  // P
  std::uint32_t div = 12;    // D
  std::uint32_t it = 1;      // I
};

// One decoded instruction: its class and fixed cycles, and, for a write of the PC, what it
// costs when not taken; refill is the number of pipeline refills (P) when taken.
struct Insn {
  std::uint32_t addr = 0;
  std::uint8_t size = 2;
  std::uint8_t cls = kAlu;
  std::uint8_t cls_not_taken = kAlu;
  std::uint8_t refill = 0;
  std::uint16_t cycles = 1;
  std::uint16_t cycles_not_taken = 1;
  bool writes_pc = false;
  bool always_taken = false;   // an unconditional direct branch
  bool in_it_block = false;    // a non-branch instruction under an IT condition
  std::uint32_t function = 0;  // index into Functions (0: no symbol covers the address)
};

struct Tb {
  std::uint32_t pc = 0;
  std::vector<Insn> insns;
};

// Counters of a region, cumulative from its start.
struct Counters {
  std::array<std::uint64_t, kClassCount> n{};
  std::array<std::uint64_t, kClassCount> fixed{};
  std::array<std::uint64_t, kClassCount> refills{};
  std::uint64_t insns = 0;
  std::uint64_t it_block = 0;        // non-branch instructions under an IT condition
  std::uint64_t it_block_extra = 0;  // their cycles above one each

  void add(std::uint8_t cls, std::uint32_t cycles, std::uint32_t refill) {
    ++n[cls];
    fixed[cls] += cycles;
    refills[cls] += refill;
    ++insns;
  }
  Counters minus(const Counters& o) const {
    Counters d;
    for (std::size_t k = 0; k < kClassCount; ++k) {
      d.n[k] = n[k] - o.n[k];
      d.fixed[k] = fixed[k] - o.fixed[k];
      d.refills[k] = refills[k] - o.refills[k];
    }
    d.insns = insns - o.insns;
    d.it_block = it_block - o.it_block;
    d.it_block_extra = it_block_extra - o.it_block_extra;
    return d;
  }
  std::uint64_t total_refills() const {
    std::uint64_t r = 0;
    for (std::uint64_t v : refills)
      r += v;
    return r;
  }
  std::uint64_t cycles(std::uint32_t p) const {
    std::uint64_t c = 0;
    for (std::size_t k = 0; k < kClassCount; ++k)
      c += fixed[k] + refills[k] * p;
    return c;
  }
  std::uint64_t class_cycles(std::size_t k, std::uint32_t p) const {
    return fixed[k] + refills[k] * p;
  }
};

// ---------------------------------------------------------------------------------------------
// Decoding capstone's Thumb-2 disassembly.

bool is_cond(std::string_view s) {
  static constexpr std::string_view conds[] = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs",
                                               "vc", "hi", "ls", "ge", "lt", "gt", "le", "al"};
  return std::find(std::begin(conds), std::end(conds), s) != std::end(conds);
}

enum class Base : std::uint8_t {
  unknown,
  alu,
  mul,
  div,
  load,
  store,
  ldrd,
  strd,
  ldm,
  stm,
  b,
  bl,
  blx,
  bx,
  cbz,
  tb,
  barrier_d,
  barrier_i,
  system,
  fp_alu,
  fp_mac,
  fp_divsqrt,
  vldr,
  vstr,
  vldm,
  vstm,
  vmov,
  fp_status,
  other,
};

const std::unordered_map<std::string_view, Base>& base_table() {
  static const std::unordered_map<std::string_view, Base> table = [] {
    std::unordered_map<std::string_view, Base> t;
    for (std::string_view m :
         {"mov",    "mvn",     "add",    "adc",     "sub",    "sbc",     "rsb",     "adr",
          "and",    "orr",     "orn",    "eor",     "bic",    "tst",     "teq",     "cmp",
          "cmn",    "lsl",     "lsr",    "asr",     "ror",    "rrx",     "clz",     "rbit",
          "rev",    "rev16",   "revsh",  "sxtb",    "sxth",   "uxtb",    "uxth",    "sxtb16",
          "uxtb16", "sxtab",   "sxtah",  "uxtab",   "uxtah",  "sxtab16", "uxtab16", "ubfx",
          "sbfx",   "bfc",     "bfi",    "ssat",    "usat",   "ssat16",  "usat16",  "movw",
          "movt",   "addw",    "subw",   "nop",     "neg",    "sel",     "pkhbt",   "pkhtb",
          "qadd",   "qsub",    "qdadd",  "qdsub",   "qadd8",  "qadd16",  "qsub8",   "qsub16",
          "qasx",   "qsax",    "sadd8",  "sadd16",  "ssub8",  "ssub16",  "sasx",    "ssax",
          "uadd8",  "uadd16",  "usub8",  "usub16",  "uasx",   "usax",    "shadd8",  "shadd16",
          "shsub8", "shsub16", "shasx",  "shsax",   "uhadd8", "uhadd16", "uhsub8",  "uhsub16",
          "uhasx",  "uhsax",   "uqadd8", "uqadd16", "uqsub8", "uqsub16", "uqasx",   "uqsax",
          "sev",    "wfe",     "wfi",    "yield",   "clrex",  "pld",     "pli"}) {
      t.emplace(m, Base::alu);
    }
    for (std::string_view m :
         {"mul",    "mla",     "mls",     "umull",   "smull",   "umlal",   "smlal",  "umaal",
          "smmul",  "smmulr",  "smmla",   "smmlar",  "smmls",   "smmlsr",  "smulbb", "smulbt",
          "smultb", "smultt",  "smulwb",  "smulwt",  "smlabb",  "smlabt",  "smlatb", "smlatt",
          "smlawb", "smlawt",  "smlad",   "smladx",  "smlsd",   "smlsdx",  "smlald", "smlaldx",
          "smlsld", "smlsldx", "smlalbb", "smlalbt", "smlaltb", "smlaltt", "smuad",  "smuadx",
          "smusd",  "smusdx",  "usad8",   "usada8"}) {
      t.emplace(m, Base::mul);
    }
    t.emplace("sdiv", Base::div);
    t.emplace("udiv", Base::div);
    for (std::string_view m : {"ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "ldrt", "ldrbt", "ldrht",
                               "ldrsbt", "ldrsht", "ldrex", "ldrexb", "ldrexh"}) {
      t.emplace(m, Base::load);
    }
    for (std::string_view m :
         {"str", "strb", "strh", "strt", "strbt", "strht", "strex", "strexb", "strexh"}) {
      t.emplace(m, Base::store);
    }
    t.emplace("ldrd", Base::ldrd);
    t.emplace("strd", Base::strd);
    for (std::string_view m : {"ldm", "ldmia", "ldmdb", "ldmea", "ldmfd", "pop"}) {
      t.emplace(m, Base::ldm);
    }
    for (std::string_view m : {"stm", "stmia", "stmdb", "stmea", "stmfd", "push"}) {
      t.emplace(m, Base::stm);
    }
    t.emplace("b", Base::b);
    t.emplace("bl", Base::bl);
    t.emplace("blx", Base::blx);
    t.emplace("bx", Base::bx);
    t.emplace("cbz", Base::cbz);
    t.emplace("cbnz", Base::cbz);
    t.emplace("tbb", Base::tb);
    t.emplace("tbh", Base::tb);
    t.emplace("dsb", Base::barrier_d);
    t.emplace("dmb", Base::barrier_d);
    t.emplace("isb", Base::barrier_i);
    for (std::string_view m : {"mrs", "msr", "cpsid", "cpsie"})
      t.emplace(m, Base::system);
    for (std::string_view m :
         {"vadd",   "vsub",   "vmul",   "vnmul",  "vneg",   "vabs",   "vcmp",   "vcmpe",  "vcvt",
          "vcvtr",  "vcvtb",  "vcvtt",  "vcvta",  "vcvtn",  "vcvtp",  "vcvtm",  "vmaxnm", "vminnm",
          "vrinta", "vrintn", "vrintp", "vrintm", "vrintr", "vrintx", "vrintz", "vsel"}) {
      t.emplace(m, Base::fp_alu);
    }
    for (std::string_view m :
         {"vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms"}) {
      t.emplace(m, Base::fp_mac);
    }
    t.emplace("vdiv", Base::fp_divsqrt);
    t.emplace("vsqrt", Base::fp_divsqrt);
    t.emplace("vldr", Base::vldr);
    t.emplace("vstr", Base::vstr);
    for (std::string_view m : {"vldm", "vldmia", "vldmdb", "vpop"})
      t.emplace(m, Base::vldm);
    for (std::string_view m : {"vstm", "vstmia", "vstmdb", "vpush"})
      t.emplace(m, Base::vstm);
    t.emplace("vmov", Base::vmov);
    t.emplace("vmrs", Base::fp_status);
    t.emplace("vmsr", Base::fp_status);
    for (std::string_view m : {"bkpt", "svc", "udf"})
      t.emplace(m, Base::other);
    return t;
  }();
  return table;
}

struct Mnemonic {
  Base base = Base::unknown;
  bool cond = false;  // a condition code suffix
  int it_count = 0;   // for IT: the instructions it makes conditional
};

Mnemonic decode_mnemonic(std::string_view raw) {
  std::string name(raw);
  // Width qualifiers, and the data types of the floating-point mnemonics.
  if (name.size() > 2 && (name.ends_with(".w") || name.ends_with(".n"))) {
    name.resize(name.size() - 2);
  }
  if (!name.empty() && name[0] == 'v') {
    const std::size_t dot = name.find('.');
    if (dot != std::string::npos)
      name.resize(dot);
  }
  Mnemonic m;
  if (name.size() >= 2 && name.size() <= 5 && name.starts_with("it") &&
      name.find_first_not_of("te", 2) == std::string::npos) {
    m.base = Base::alu;  // replaced by the caller
    m.it_count = static_cast<int>(name.size()) - 1;
    return m;
  }
  const auto& t = base_table();
  const std::string_view s(name);
  auto find = [&](std::string_view b) -> std::optional<Base> {
    const auto it = t.find(b);
    if (it == t.end())
      return std::nullopt;
    return it->second;
  };
  if (auto b = find(s)) {
    m.base = *b;
    return m;
  }
  if (s.size() > 2 && is_cond(s.substr(s.size() - 2))) {
    if (auto b = find(s.substr(0, s.size() - 2))) {
      m.base = *b;
      m.cond = true;
      return m;
    }
  }
  if (s.size() > 1 && s.back() == 's') {
    if (auto b = find(s.substr(0, s.size() - 1))) {
      m.base = *b;
      return m;
    }
  }
  if (s.size() > 3 && is_cond(s.substr(s.size() - 2)) && s[s.size() - 3] == 's') {
    if (auto b = find(s.substr(0, s.size() - 3))) {
      m.base = *b;
      m.cond = true;
      return m;
    }
  }
  return m;
}

bool is_core_register(std::string_view r) {
  static constexpr std::string_view regs[] = {"r0", "r1", "r2", "r3",  "r4",  "r5",  "r6",
                                              "r7", "r8", "r9", "r10", "r11", "r12", "sb",
                                              "sl", "fp", "ip", "sp",  "lr",  "pc"};
  return std::find(std::begin(regs), std::end(regs), r) != std::end(regs);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split_operands(std::string_view ops) {
  std::vector<std::string_view> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const char c = ops[k];
    if (c == '[' || c == '{')
      ++depth;
    if (c == ']' || c == '}')
      --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(ops.substr(start, k - start)));
      start = k + 1;
    }
  }
  if (start < ops.size())
    out.push_back(trim(ops.substr(start)));
  return out;
}

// The registers of a {...} list: their number, whether the PC is one, whether they are doubles.
struct RegList {
  std::uint32_t count = 0;
  bool pc = false;
  bool doubles = false;
};

RegList register_list(std::string_view ops) {
  RegList r;
  const std::size_t open = ops.find('{');
  const std::size_t close = ops.find('}');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) {
    return r;
  }
  for (std::string_view reg : split_operands(ops.substr(open + 1, close - open - 1))) {
    if (reg.empty())
      continue;
    const std::size_t dash = reg.find('-');
    if (dash != std::string_view::npos) {
      // A range such as d8-d15 or r4-r7.
      const std::string_view lo = trim(reg.substr(0, dash));
      const std::string_view hi = trim(reg.substr(dash + 1));
      const int a = std::atoi(std::string(lo.substr(1)).c_str());
      const int b = std::atoi(std::string(hi.substr(1)).c_str());
      r.count += b >= a ? static_cast<std::uint32_t>(b - a + 1) : 1U;
      if (lo[0] == 'd')
        r.doubles = true;
      continue;
    }
    ++r.count;
    if (reg == "pc")
      r.pc = true;
    if (reg[0] == 'd')
      r.doubles = true;
  }
  return r;
}

struct Unknown {
  std::unordered_map<std::string, std::uint64_t> mnemonics;
};

Unknown& unknown_mnemonics() {
  static Unknown u;
  return u;
}

// What each mnemonic of the translated code was taken for (--mnemonics): its classes and
// cycle range, taken and not taken.
struct Seen {
  std::uint64_t translated = 0;
  std::uint32_t classes = 0;  // bit set
  std::uint32_t min_cycles = 0xFFFF;
  std::uint32_t max_cycles = 0;
  bool writes_pc = false;
};

std::unordered_map<std::string, Seen>& seen_mnemonics() {
  static std::unordered_map<std::string, Seen> s;
  return s;
}

// Classifies one instruction from its mnemonic and operands under the model.
void classify(Insn& in, std::string_view mnemonic, std::string_view operands, const Model& model,
              int& it_remaining) {
  const Mnemonic m = decode_mnemonic(mnemonic);
  const std::vector<std::string_view> ops = split_operands(operands);
  const bool first_is_pc = !ops.empty() && ops[0] == "pc";
  const bool under_it = it_remaining > 0;
  if (it_remaining > 0)
    --it_remaining;
  auto set = [&](Cls cls, std::uint32_t cycles) {
    in.cls = in.cls_not_taken = cls;
    in.cycles = in.cycles_not_taken = static_cast<std::uint16_t>(cycles);
  };
  auto pc_write = [&](Cls taken, std::uint32_t cycles, Cls not_taken,
                      std::uint32_t cycles_not_taken) {
    in.writes_pc = true;
    in.cls = taken;
    in.cycles = static_cast<std::uint16_t>(cycles);
    in.refill = 1;
    in.cls_not_taken = not_taken;
    in.cycles_not_taken = static_cast<std::uint16_t>(cycles_not_taken);
  };
  if (m.it_count > 0) {
    set(kIt, model.it);
    it_remaining = m.it_count;
  }
  switch (m.it_count > 0 ? Base::unknown : m.base) {
    case Base::alu:
      if (first_is_pc) {
        pc_write(kBranchIndirect, 1, kAlu, 1);
      } else {
        set(kAlu, 1);
      }
      break;
    case Base::mul:
      set(kMul, 1);
      break;
    case Base::div:
      set(kDiv, model.div);
      break;
    case Base::load:
      if (first_is_pc) {
        pc_write(kLoadPc, 2, kLoad, 2);
      } else {
        set(kLoad, 2);
      }
      break;
    case Base::store:
      set(kStore, 2);
      break;
    case Base::ldrd:
      set(kLoadPair, 3);
      break;
    case Base::strd:
      set(kStorePair, 3);
      break;
    case Base::ldm: {
      const RegList r = register_list(operands);
      if (r.pc) {
        pc_write(kReturnPop, 1 + r.count, kLoadMultiple, 1 + r.count);
      } else {
        set(kLoadMultiple, 1 + r.count);
      }
      break;
    }
    case Base::stm:
      set(kStoreMultiple, 1 + register_list(operands).count);
      break;
    case Base::b:
    case Base::cbz:
      pc_write(kBranchTaken, 1, kBranchNotTaken, 1);
      in.always_taken = m.base == Base::b && !m.cond && !under_it;
      break;
    case Base::bl:
      pc_write(kCall, 1, kBranchNotTaken, 1);
      in.always_taken = !m.cond && !under_it;
      break;
    case Base::blx:
      pc_write(kCall, 1, kBranchNotTaken, 1);
      break;
    case Base::bx:
      pc_write(kBranchIndirect, 1, kBranchNotTaken, 1);
      break;
    case Base::tb:
      pc_write(kTableBranch, 2, kBranchNotTaken, 1);
      in.always_taken = true;
      break;
    case Base::barrier_d:
      set(kBarrier, 1);
      break;
    case Base::barrier_i:
      set(kBarrier, 1);
      in.refill = 1;
      break;
    case Base::system:
      set(kSystem, 2);
      break;
    case Base::fp_alu:
      set(kFpAlu, 1);
      break;
    case Base::fp_mac:
      set(kFpMac, 3);
      break;
    case Base::fp_divsqrt:
      set(kFpDivSqrt, 14);
      break;
    case Base::vldr:
      set(kFpLoad, !ops.empty() && !ops[0].empty() && ops[0][0] == 'd' ? 3 : 2);
      break;
    case Base::vstr:
      set(kFpStore, !ops.empty() && !ops[0].empty() && ops[0][0] == 'd' ? 3 : 2);
      break;
    case Base::vldm: {
      const RegList r = register_list(operands);
      set(kFpLoadMultiple, 1 + (r.doubles ? 2 : 1) * r.count);
      break;
    }
    case Base::vstm: {
      const RegList r = register_list(operands);
      set(kFpStoreMultiple, 1 + (r.doubles ? 2 : 1) * r.count);
      break;
    }
    case Base::vmov: {
      bool core = false;
      bool half = false;
      for (std::string_view o : ops) {
        const std::size_t bracket = o.find('[');
        if (bracket != std::string_view::npos)
          half = true;
        if (is_core_register(o))
          core = true;
      }
      if (core) {
        set(half ? kFpMoveHalf : kFpMoveCore, half ? 1 : 2);
      } else {
        set(kFpAlu, 1);
      }
      break;
    }
    case Base::fp_status:
      set(kFpStatus, 1);
      break;
    case Base::other:
      set(kOther, 1);
      break;
    case Base::unknown:
      if (m.it_count > 0)
        break;
      set(kOther, 1);
      ++unknown_mnemonics().mnemonics[std::string(mnemonic)];
      break;
  }
  if (!in.writes_pc && (under_it || m.cond))
    in.in_it_block = true;
  Seen& seen = seen_mnemonics()[std::string(mnemonic)];
  ++seen.translated;
  seen.classes |= (1U << in.cls) | (1U << in.cls_not_taken);
  seen.min_cycles = std::min<std::uint32_t>({seen.min_cycles, in.cycles, in.cycles_not_taken});
  seen.max_cycles = std::max<std::uint32_t>({seen.max_cycles, in.cycles, in.cycles_not_taken});
  seen.writes_pc = seen.writes_pc || in.writes_pc;
}

// ---------------------------------------------------------------------------------------------
// Parsing the trace.

bool parse_hex(std::string_view s, std::uint64_t& v) {
  if (s.starts_with("0x"))
    s.remove_prefix(2);
  if (s.empty())
    return false;
  v = 0;
  for (char c : s) {
    std::uint64_t d;
    if (c >= '0' && c <= '9') {
      d = static_cast<std::uint64_t>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      d = static_cast<std::uint64_t>(c - 'a' + 10);
    } else if (c >= 'A' && c <= 'F') {
      d = static_cast<std::uint64_t>(c - 'A' + 10);
    } else {
      return false;
    }
    v = v * 16U + d;
  }
  return true;
}

bool is_hex4(std::string_view s, std::size_t at) {
  if (at + 4 > s.size())
    return false;
  for (std::size_t k = at; k < at + 4; ++k) {
    const char c = s[k];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
      return false;
  }
  return true;
}

struct Region {
  Counters whole;  // the firmware's whole= span: after the first read, to the last
  std::uint64_t region_insns = 0;
  std::uint64_t io_reads = 0;
  bool span_ok = false;
  std::vector<std::uint64_t> function_insns;  // the whole= span's instructions per function
};

// The firmware's functions (--symbols: `arm-none-eabi-nm -S -C --defined-only` of the ELF), for
// the instructions per function of the worst cycles (--symbols). Names are shortened to the
// function's qualified name, without template arguments, parameters and clone suffixes, so that
// the copies of one function (its instantiations and clones) count together.
class Functions {
 public:
  // Index 0 stands for an address that no function symbol covers.
  Functions() : names_{"(no symbol)"} {}

  bool load(const char* path) {
    std::ifstream in(path);
    if (!in) {
      std::fprintf(stderr, "sins_m4_estimate: cannot open %s: %s\n", path, std::strerror(errno));
      return false;
    }
    std::string line;
    while (std::getline(in, line)) {
      // ADDRESS SIZE TYPE NAME (NAME may contain spaces); symbols without a size are skipped.
      const std::string_view v(line);
      const std::size_t s1 = v.find(' ');
      const std::size_t s2 = s1 == std::string_view::npos ? s1 : v.find(' ', s1 + 1);
      const std::size_t s3 = s2 == std::string_view::npos ? s2 : v.find(' ', s2 + 1);
      if (s3 == std::string_view::npos || s3 != s2 + 2)
        continue;
      const char type = v[s2 + 1];
      if (type != 't' && type != 'T' && type != 'w' && type != 'W')
        continue;
      std::uint64_t addr = 0;
      std::uint64_t size = 0;
      if (!parse_hex(v.substr(0, s1), addr) || !parse_hex(v.substr(s1 + 1, s2 - s1 - 1), size) ||
          size == 0)
        continue;
      const std::string name = short_name(v.substr(s3 + 1));
      auto [it, fresh] = index_.try_emplace(name, static_cast<std::uint32_t>(names_.size()));
      if (fresh)
        names_.push_back(name);
      const auto start = static_cast<std::uint32_t>(addr & ~1ULL);
      ranges_.push_back({start, static_cast<std::uint32_t>(start + size), it->second});
    }
    std::sort(ranges_.begin(), ranges_.end(),
              [](const Range& a, const Range& b) { return a.start < b.start; });
    return true;
  }

  [[nodiscard]] std::uint32_t at(std::uint32_t addr) const {
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), addr,
                               [](std::uint32_t a, const Range& r) { return a < r.start; });
    if (it == ranges_.begin())
      return 0;
    --it;
    return addr < it->end ? it->function : 0;
  }

  [[nodiscard]] std::size_t size() const { return names_.size(); }
  [[nodiscard]] bool empty() const { return ranges_.empty(); }
  [[nodiscard]] const std::string& name(std::size_t k) const { return names_[k]; }

  // "ns::Class<T>::f(args) [clone .constprop.0]" -> "ns::Class::f"; "operator<" and the like keep
  // their own angle brackets and parentheses.
  static std::string short_name(std::string_view full) {
    const std::size_t clone = full.find(" [clone");
    if (clone != std::string_view::npos)
      full = full.substr(0, clone);
    // "(anonymous namespace)" is a name, not a parameter list.
    std::string text(full);
    for (std::size_t at = text.find("(anonymous namespace)"); at != std::string::npos;
         at = text.find("(anonymous namespace)"))
      text.replace(at, std::strlen("(anonymous namespace)"), "{anonymous}");
    full = text;
    std::string out;
    int angle = 0;
    int paren = 0;
    for (std::size_t k = 0; k < full.size(); ++k) {
      const char c = full[k];
      if (angle == 0 && paren == 0 && full.substr(k).starts_with("operator")) {
        // The operator's own symbol: copied as it is, up to its parameter list.
        std::size_t j = k + std::strlen("operator");
        while (j < full.size() && full[j] != '(' && full[j] != '<')
          ++j;
        if (j < full.size() && (j == k + std::strlen("operator") || full[j - 1] == ' ')) {
          // operator<, operator<<, operator() and so on: the symbol starts with it.
          j += (full.substr(j).starts_with("()") || full.substr(j).starts_with("<<")) ? 2U : 1U;
        }
        out.append(full.substr(k, j - k));
        k = j - 1;
        continue;
      }
      if (c == '<') {
        ++angle;
      } else if (c == '>' && angle > 0) {
        --angle;
      } else if (c == '(') {
        ++paren;
      } else if (c == ')' && paren > 0) {
        --paren;
      } else if (angle == 0 && paren == 0) {
        out += c;
      }
    }
    // A return type in front ("void f", "Mat3 f"): keep the last word.
    const std::size_t space = out.rfind(' ');
    if (space != std::string::npos)
      out.erase(0, space + 1);
    return out;
  }

 private:
  struct Range {
    std::uint32_t start;
    std::uint32_t end;
    std::uint32_t function;
  };
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::uint32_t> index_;
  std::vector<Range> ranges_;
};

class TraceReader {
 public:
  TraceReader(std::uint32_t begin, std::uint32_t end, Model model, const Functions* functions)
      : begin_(begin),
        end_(end),
        model_(model),
        functions_(functions),
        function_insns_(functions != nullptr ? functions->size() : 0U) {}

  void line(std::string_view s) {
    ++lines_;
    if (s.empty())
      return;
    switch (s[0]) {
      case 'T':
        if (s.starts_with("Trace ")) {
          trace(s);
          return;
        }
        break;
      case '0':
        if (s.starts_with("0x") && in_block_) {
          insn(s);
          return;
        }
        break;
      case 'I':
        if (s.starts_with("IN:")) {
          pending_ = Tb{};
          pending_it_ = 0;
          in_block_ = true;
          return;
        }
        break;
      case '-':
        if (s.starts_with("----"))
          return;
        break;
      case 'c':
        if (s.starts_with("cpu_io_recompile: rewound execution of TB to ")) {
          rewound(s.substr(std::strlen("cpu_io_recompile: rewound execution of TB to ")));
          return;
        }
        break;
      case 'S':
        if (s.starts_with("Stopped execution of TB chain before ")) {
          stopped(s.substr(std::strlen("Stopped execution of TB chain before ")));
          return;
        }
        break;
      default:
        break;
    }
    if (other_lines_++ < 5) {
      std::fprintf(stderr, "sins_m4_estimate: line %llu not understood: %.*s\n",
                   static_cast<unsigned long long>(lines_), static_cast<int>(s.size()), s.data());
    }
  }

  void finish() {
    settle(std::nullopt);
    if (active_) {
      std::fprintf(stderr, "sins_m4_estimate: the trace ends inside a measured region\n");
      ++errors_;
    }
  }

  const std::vector<Region>& regions() const { return regions_; }
  std::uint64_t lines() const { return lines_; }
  std::uint64_t executions() const { return executions_; }
  std::uint64_t translations() const { return translations_; }
  std::uint64_t errors() const { return errors_; }
  std::uint64_t other_lines() const { return other_lines_; }

 private:
  void insn(std::string_view s) {
    // 0x000050fa:  f7fd fcd9  bl       #0x2ab0
    const std::size_t colon = s.find(':');
    std::uint64_t addr = 0;
    if (colon == std::string_view::npos || !parse_hex(s.substr(0, colon), addr)) {
      bad(s);
      return;
    }
    std::size_t at = colon + 1;
    while (at < s.size() && s[at] == ' ')
      ++at;
    if (!is_hex4(s, at)) {
      bad(s);
      return;
    }
    Insn in;
    in.addr = static_cast<std::uint32_t>(addr);
    at += 4;
    if (at + 1 < s.size() && s[at] == ' ' && is_hex4(s, at + 1) &&
        (at + 5 >= s.size() || s[at + 5] == ' ')) {
      in.size = 4;
      at += 5;
    }
    while (at < s.size() && s[at] == ' ')
      ++at;
    std::size_t mend = at;
    while (mend < s.size() && s[mend] != ' ')
      ++mend;
    const std::string_view mnemonic = s.substr(at, mend - at);
    const std::string_view operands = trim(s.substr(mend));
    classify(in, mnemonic, operands, model_, pending_it_);
    if (functions_ != nullptr)
      in.function = functions_->at(in.addr);
    pending_.insns.push_back(in);
  }

  void trace(std::string_view s) {
    // Trace 0: 0x7f079c0772c0 [00800400/000050f8/00000010/ff020200] symbol
    const std::size_t p0 = s.find("0x");
    const std::size_t lb = s.find('[');
    const std::size_t rb = s.find(']');
    std::uint64_t host = 0;
    if (p0 == std::string_view::npos || lb == std::string_view::npos ||
        rb == std::string_view::npos || rb < lb) {
      bad(s);
      return;
    }
    std::string_view ptr = s.substr(p0, lb - p0);
    ptr = trim(ptr);
    if (!parse_hex(ptr, host)) {
      bad(s);
      return;
    }
    std::uint64_t f[4] = {0, 0, 0, 0};
    std::string_view fields = s.substr(lb + 1, rb - lb - 1);
    for (int k = 0; k < 4; ++k) {
      const std::size_t slash = fields.find('/');
      const std::string_view v = fields.substr(0, slash);
      if (!parse_hex(v, f[k])) {
        bad(s);
        return;
      }
      if (slash == std::string_view::npos)
        break;
      fields.remove_prefix(slash + 1);
    }
    const auto pc = static_cast<std::uint32_t>(f[1]);
    const auto cflags = static_cast<std::uint32_t>(f[3]);
    ++executions_;

    // The TB that ran before this one is now complete: account for it, with this pc as the
    // continuation of its last instruction.
    settle(pc);

    const Tb* tb = nullptr;
    if (in_block_) {
      in_block_ = false;
      if (!pending_.insns.empty() && pending_.insns.front().addr == pc) {
        pending_.pc = pc;
        ++translations_;
        auto [it, fresh] = tbs_.try_emplace(host, std::move(pending_));
        if (!fresh)
          it->second = std::move(pending_);
        tb = &it->second;
      } else {
        std::fprintf(stderr,
                     "sins_m4_estimate: a translation at 0x%08x is followed by the execution "
                     "of 0x%08x\n",
                     pending_.insns.empty() ? 0U : pending_.insns.front().addr, pc);
        ++errors_;
      }
      pending_ = Tb{};
    }
    if (tb == nullptr) {
      const auto it = tbs_.find(host);
      if (it == tbs_.end() || it->second.pc != pc) {
        std::fprintf(stderr, "sins_m4_estimate: execution of an untranslated TB at 0x%08x\n", pc);
        ++errors_;
        current_ = nullptr;
        return;
      }
      tb = &it->second;
    }

    if (pc == begin_) {
      // A new measured region starts with this TB.
      if (active_) {
        std::fprintf(stderr, "sins_m4_estimate: a measured region starts inside another\n");
        ++errors_;
      }
      active_ = true;
      counters_ = Counters{};
      first_io_.reset();
      last_io_.reset();
      io_reads_ = 0;
      std::fill(function_insns_.begin(), function_insns_.end(), 0U);
    } else if (pc == end_ && active_) {
      close_region();
    }
    current_ = tb;
    current_host_ = host;
    current_executed_ = tb->insns.size();
    current_io_ = (cflags & 0x8000U) != 0U;
  }

  void rewound(std::string_view rest) {
    std::uint64_t addr = 0;
    if (!parse_hex(trim(rest), addr) || current_ == nullptr) {
      bad(rest);
      return;
    }
    const auto& insns = current_->insns;
    std::size_t k = 0;
    while (k < insns.size() && insns[k].addr != addr)
      ++k;
    if (k == insns.size()) {
      std::fprintf(stderr, "sins_m4_estimate: rewound to 0x%08llx, outside the TB at 0x%08x\n",
                   static_cast<unsigned long long>(addr), current_->pc);
      ++errors_;
      return;
    }
    current_executed_ = std::min(current_executed_, k);
  }

  void stopped(std::string_view rest) {
    // 0x7f079c076a00 [000050ec] symbol
    const std::size_t sp = rest.find(' ');
    std::uint64_t host = 0;
    if (!parse_hex(rest.substr(0, sp), host) || current_ == nullptr) {
      bad(rest);
      return;
    }
    if (host != current_host_) {
      std::fprintf(stderr, "sins_m4_estimate: a stopped TB is not the one last traced\n");
      ++errors_;
      return;
    }
    current_executed_ = 0;
  }

  // Accounts for the TB last traced, now that the next pc (if any) is known.
  void settle(std::optional<std::uint32_t> next_pc) {
    const Tb* tb = current_;
    current_ = nullptr;
    if (tb == nullptr || !active_)
      return;
    const std::size_t executed = current_executed_;
    if (!function_insns_.empty()) {
      for (std::size_t k = 0; k < executed; ++k)
        ++function_insns_[tb->insns[k].function];
    }
    for (std::size_t k = 0; k < executed; ++k) {
      const Insn& in = tb->insns[k];
      if (in.writes_pc) {
        bool taken = true;
        if (!in.always_taken) {
          if (k + 1 < tb->insns.size()) {
            taken = false;  // not the TB's end: the TB continued past it
          } else if (next_pc) {
            taken = *next_pc != in.addr + in.size;
          }
        }
        if (taken) {
          counters_.add(in.cls, in.cycles, in.refill);
        } else {
          counters_.add(in.cls_not_taken, in.cycles_not_taken, 0);
        }
      } else {
        counters_.add(in.cls, in.cycles, in.refill);
        if (in.in_it_block) {
          ++counters_.it_block;
          counters_.it_block_extra += in.cycles > 1U ? in.cycles - 1U : 0U;
        }
      }
    }
    if (current_io_ && executed == tb->insns.size() && executed > 0) {
      // A device access: the firmware's counter reads are the first and the last of a region.
      ++io_reads_;
      if (!first_io_) {
        first_io_ = counters_;
        first_io_functions_ = function_insns_;
      }
      last_io_ = counters_;
      last_io_functions_ = function_insns_;
    }
  }

  void close_region() {
    Region r;
    r.region_insns = counters_.insns;
    r.io_reads = io_reads_;
    if (first_io_ && last_io_ && io_reads_ >= 2) {
      r.whole = last_io_->minus(*first_io_);
      r.span_ok = true;
      r.function_insns.resize(function_insns_.size());
      for (std::size_t k = 0; k < function_insns_.size(); ++k)
        r.function_insns[k] = last_io_functions_[k] - first_io_functions_[k];
    } else {
      std::fprintf(stderr,
                   "sins_m4_estimate: region %zu has %llu counter reads; it needs two or more\n",
                   regions_.size() + 1, static_cast<unsigned long long>(io_reads_));
      ++errors_;
    }
    regions_.push_back(r);
    active_ = false;
  }

  void bad(std::string_view s) {
    if (bad_lines_++ < 5) {
      std::fprintf(stderr, "sins_m4_estimate: malformed line: %.*s\n", static_cast<int>(s.size()),
                   s.data());
    }
    ++errors_;
  }

  std::uint32_t begin_;
  std::uint32_t end_;
  Model model_;
  const Functions* functions_;
  std::vector<std::uint64_t> function_insns_;  // per function, cumulative over the region
  std::vector<std::uint64_t> first_io_functions_;
  std::vector<std::uint64_t> last_io_functions_;
  std::unordered_map<std::uint64_t, Tb> tbs_;
  Tb pending_;
  int pending_it_ = 0;
  bool in_block_ = false;
  const Tb* current_ = nullptr;
  std::uint64_t current_host_ = 0;
  std::size_t current_executed_ = 0;
  bool current_io_ = false;
  bool active_ = false;
  Counters counters_;
  std::optional<Counters> first_io_;
  std::optional<Counters> last_io_;
  std::uint64_t io_reads_ = 0;
  std::vector<Region> regions_;
  std::uint64_t lines_ = 0;
  std::uint64_t executions_ = 0;
  std::uint64_t translations_ = 0;
  std::uint64_t errors_ = 0;
  std::uint64_t other_lines_ = 0;
  std::uint64_t bad_lines_ = 0;
};

// Reads LOG in large blocks. A FIFO is read without waking on every write of its writer: when a
// read finds little data, the reader sleeps a moment and lets the pipe fill.
bool read_log(const char* path, TraceReader& reader) {
  int fd = 0;
  if (std::strcmp(path, "-") != 0) {
    fd = ::open(path, O_RDONLY);
    if (fd < 0) {
      std::fprintf(stderr, "sins_m4_estimate: cannot open %s: %s\n", path, std::strerror(errno));
      return false;
    }
  }
#ifdef F_SETPIPE_SZ
  static_cast<void>(::fcntl(fd, F_SETPIPE_SZ, 1 << 20));
#endif
  constexpr std::size_t kBlock = 1U << 22;
  std::vector<char> buf(kBlock + 65536);
  std::size_t have = 0;
  for (;;) {
    const ssize_t got = ::read(fd, buf.data() + have, buf.size() - have);
    if (got < 0) {
      if (errno == EINTR)
        continue;
      std::fprintf(stderr, "sins_m4_estimate: reading %s: %s\n", path, std::strerror(errno));
      return false;
    }
    if (got == 0)
      break;
    have += static_cast<std::size_t>(got);
    std::size_t start = 0;
    for (;;) {
      const void* nl = std::memchr(buf.data() + start, '\n', have - start);
      if (nl == nullptr)
        break;
      const auto stop = static_cast<std::size_t>(static_cast<const char*>(nl) - buf.data());
      reader.line(std::string_view(buf.data() + start, stop - start));
      start = stop + 1;
    }
    std::memmove(buf.data(), buf.data() + start, have - start);
    have -= start;
    if (have == buf.size()) {
      std::fprintf(stderr, "sins_m4_estimate: a line longer than %zu bytes\n", buf.size());
      return false;
    }
    if (static_cast<std::size_t>(got) < (1U << 16)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  if (have > 0)
    reader.line(std::string_view(buf.data(), have));
  if (fd != 0)
    ::close(fd);
  reader.finish();
  return true;
}

// ---------------------------------------------------------------------------------------------
// Reporting.

struct CycleLine {
  std::string preset, scheme, motion, arrival;
  std::uint64_t whole = 0;
};

std::vector<CycleLine> read_cycle_lines(const char* path, bool& ok) {
  std::vector<CycleLine> out;
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "sins_m4_estimate: cannot read %s\n", path);
    ok = false;
    return out;
  }
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("cycle "))
      continue;
    std::vector<std::string> tok;
    std::size_t at = 0;
    while (at < line.size()) {
      const std::size_t sp = line.find(' ', at);
      const std::size_t stop = sp == std::string::npos ? line.size() : sp;
      if (stop > at)
        tok.emplace_back(line.substr(at, stop - at));
      at = stop + 1;
    }
    if (tok.size() < 6)
      continue;
    CycleLine c{tok[1], tok[2], tok[3], tok[4], 0};
    bool found = false;
    for (const std::string& t : tok) {
      if (t.starts_with("whole=")) {
        c.whole = std::strtoull(t.c_str() + 6, nullptr, 10);
        found = true;
      }
    }
    if (!found) {
      std::fprintf(stderr, "sins_m4_estimate: a cycle line without whole=: %s\n", line.c_str());
      ok = false;
    }
    out.push_back(c);
  }
  return out;
}

void print_model(const Model& m) {
  std::printf(
      "model Cortex-M4 core cycles from the instruction mix: ARM DDI 0439 (r0p1) Table "
      "3-1 (processor) and Table 7-1 (FPU), zero wait states\n");
  std::printf(
      "model P = %u (pipeline refill of a taken branch, 1 to 3 by the target's "
      "alignment and width; the P=3 figure is the upper bound), D = %u, I = %u\n",
      m.refill, m.div, m.it);
  std::printf("model %-18s %-12s %-16s %s\n", "class", "cycles", "TRM", "instructions");
  for (const ClassInfo& c : kClasses) {
    std::printf("model %-18s %-12s %-16s %s\n", c.name, c.cycles, c.reference, c.what);
  }
  std::printf(
      "model taken or not: from the next executed TB (a conditional branch or PC write "
      "is taken when execution does not continue after it)\n");
  std::printf(
      "model IT blocks: a conditional non-branch instruction is charged its full time, "
      "executed or not (the trace does not show the flags); it_block counts them, "
      "it_block_extra their cycles above one\n");
  std::printf(
      "model not modelled: load/store pipelining (an LDR or STR after an LDR may take "
      "one cycle less, 3.3.2), address-dependency stalls (+1), a floating-point result "
      "used by the next instruction (+1, 7.2.3), unaligned accesses, and the wait states "
      "of the memory system (flash at 168 MHz)\n");
}

void print_mix(const char* label, const Counters& c, const Model& m) {
  const std::uint64_t total = c.cycles(m.refill);
  std::printf("mix %s instructions=%llu cycles=%llu\n", label,
              static_cast<unsigned long long>(c.insns), static_cast<unsigned long long>(total));
  std::printf("mix   %-18s %10s %10s %7s %9s\n", "class", "count", "cycles", "share", "refills");
  for (std::size_t k = 0; k < kClassCount; ++k) {
    if (c.n[k] == 0)
      continue;
    const std::uint64_t cy = c.class_cycles(k, m.refill);
    std::printf("mix   %-18s %10llu %10llu %6.1f%% %9llu\n", kClasses[k].name,
                static_cast<unsigned long long>(c.n[k]), static_cast<unsigned long long>(cy),
                total > 0 ? 100.0 * static_cast<double>(cy) / static_cast<double>(total) : 0.0,
                static_cast<unsigned long long>(c.refills[k]));
  }
  std::printf("mix   it_block=%llu it_block_extra=%llu\n",
              static_cast<unsigned long long>(c.it_block),
              static_cast<unsigned long long>(c.it_block_extra));
}

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: sins_m4_estimate --begin ADDR --end ADDR [--firmware-output FILE] "
               "[--refill P] [--div D] [--it I] [--clock-mhz F] [--period-us T] [--regions] "
               "[--symbols NM-OUTPUT] LOG\n");
  std::exit(2);
}

std::uint32_t parse_address(const char* s) {
  std::uint64_t v = 0;
  if (!parse_hex(s, v) || v > 0xFFFFFFFFULL) {
    std::fprintf(stderr, "sins_m4_estimate: not a hexadecimal address: %s\n", s);
    std::exit(2);
  }
  return static_cast<std::uint32_t>(v & ~1ULL);  // the Thumb bit, if given
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::uint32_t> begin, end;
  const char* log = nullptr;
  const char* firmware_output = nullptr;
  Model model;
  double clock_mhz = 168.0;
  double period_us = 1000.0;
  bool print_regions = false;
  bool print_mnemonics = false;
  const char* symbols = nullptr;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a(argv[k]);
    auto value = [&]() -> const char* {
      if (k + 1 >= argc)
        usage();
      return argv[++k];
    };
    if (a == "--begin") {
      begin = parse_address(value());
    } else if (a == "--end") {
      end = parse_address(value());
    } else if (a == "--firmware-output") {
      firmware_output = value();
    } else if (a == "--refill") {
      model.refill = static_cast<std::uint32_t>(std::strtoul(value(), nullptr, 10));
    } else if (a == "--div") {
      model.div = static_cast<std::uint32_t>(std::strtoul(value(), nullptr, 10));
    } else if (a == "--it") {
      model.it = static_cast<std::uint32_t>(std::strtoul(value(), nullptr, 10));
    } else if (a == "--clock-mhz") {
      clock_mhz = std::strtod(value(), nullptr);
    } else if (a == "--period-us") {
      period_us = std::strtod(value(), nullptr);
    } else if (a == "--regions") {
      print_regions = true;
    } else if (a == "--mnemonics") {
      print_mnemonics = true;
    } else if (a == "--symbols") {
      symbols = value();
    } else if (a == "--model") {
      print_model(model);
      return 0;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      usage();
    } else if (log == nullptr) {
      log = argv[k];
    } else {
      usage();
    }
  }
  if (!begin || !end || log == nullptr || clock_mhz <= 0.0)
    usage();

  Functions functions;
  if (symbols != nullptr && !functions.load(symbols))
    return 1;
  TraceReader reader(*begin, *end, model, functions.empty() ? nullptr : &functions);
  if (!read_log(log, reader))
    return 1;
  int rc = reader.errors() > 0 ? 1 : 0;
  const std::vector<Region>& regions = reader.regions();

  print_model(model);
  std::printf("trace lines=%llu tb_executions=%llu translations=%llu regions=%zu\n",
              static_cast<unsigned long long>(reader.lines()),
              static_cast<unsigned long long>(reader.executions()),
              static_cast<unsigned long long>(reader.translations()), regions.size());
  for (const auto& [name, count] : unknown_mnemonics().mnemonics) {
    std::printf("unknown mnemonic %s (translated %llu times), counted as 'other'\n", name.c_str(),
                static_cast<unsigned long long>(count));
  }

  if (print_mnemonics) {
    std::vector<std::pair<std::string, Seen>> list(seen_mnemonics().begin(),
                                                   seen_mnemonics().end());
    std::sort(list.begin(), list.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [name, seen] : list) {
      std::string cls;
      for (std::size_t k = 0; k < kClassCount; ++k) {
        if ((seen.classes & (1U << k)) == 0U)
          continue;
        if (!cls.empty())
          cls += '|';
        cls += kClasses[k].name;
      }
      std::printf("mnemonic %-12s class=%s fixed_cycles=%u..%u%s translated=%llu\n", name.c_str(),
                  cls.c_str(), seen.min_cycles, seen.max_cycles,
                  seen.writes_pc ? " (+P when taken)" : "",
                  static_cast<unsigned long long>(seen.translated));
    }
  }

  std::vector<CycleLine> cycles;
  if (firmware_output != nullptr) {
    bool ok = true;
    cycles = read_cycle_lines(firmware_output, ok);
    if (!ok)
      rc = 1;
    if (cycles.size() != regions.size()) {
      std::fprintf(stderr, "sins_m4_estimate: %zu cycle lines but %zu measured regions\n",
                   cycles.size(), regions.size());
      rc = 1;
    }
  }

  if (print_regions || firmware_output == nullptr) {
    for (std::size_t k = 0; k < regions.size(); ++k) {
      const Region& r = regions[k];
      std::printf(
          "region %zu instructions=%llu cycles=%llu refills=%llu cycles_p3=%llu "
          "region_instructions=%llu markers=%llu counter_reads=%llu\n",
          k + 1, static_cast<unsigned long long>(r.whole.insns),
          static_cast<unsigned long long>(r.whole.cycles(model.refill)),
          static_cast<unsigned long long>(r.whole.total_refills()),
          static_cast<unsigned long long>(r.whole.cycles(3)),
          static_cast<unsigned long long>(r.region_insns),
          static_cast<unsigned long long>(r.region_insns - r.whole.insns),
          static_cast<unsigned long long>(r.io_reads));
    }
  }
  if (firmware_output == nullptr)
    return rc;

  // One estimate per cycle line, the check against whole=, the worst case per scheme.
  const std::size_t n = std::min(cycles.size(), regions.size());
  std::size_t mismatches = 0;
  struct Group {
    std::string preset, scheme;
    std::size_t worst = 0;        // by estimated cycles
    std::size_t worst_whole = 0;  // by instructions (the firmware's worst)
    std::vector<std::uint64_t> markers;
    std::size_t count = 0;
  };
  std::vector<Group> groups;
  for (std::size_t k = 0; k < n; ++k) {
    const CycleLine& c = cycles[k];
    const Region& r = regions[k];
    std::printf("estimate %s %s %s %s instructions=%llu cycles=%llu\n", c.preset.c_str(),
                c.scheme.c_str(), c.motion.c_str(), c.arrival.c_str(),
                static_cast<unsigned long long>(r.whole.insns),
                static_cast<unsigned long long>(r.whole.cycles(model.refill)));
    if (r.whole.insns != c.whole) {
      std::fprintf(
          stderr, "sins_m4_estimate: %s %s %s %s: the trace has %llu instructions, whole=%llu\n",
          c.preset.c_str(), c.scheme.c_str(), c.motion.c_str(), c.arrival.c_str(),
          static_cast<unsigned long long>(r.whole.insns), static_cast<unsigned long long>(c.whole));
      ++mismatches;
    }
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
      return x.preset == c.preset && x.scheme == c.scheme;
    });
    if (g == groups.end()) {
      groups.push_back(Group{c.preset, c.scheme, k, k, {}, 0});
      g = groups.end() - 1;
    }
    ++g->count;
    if (r.whole.cycles(model.refill) > regions[g->worst].whole.cycles(model.refill))
      g->worst = k;
    if (c.whole > cycles[g->worst_whole].whole)
      g->worst_whole = k;
    const std::uint64_t markers = r.region_insns - r.whole.insns;
    if (std::find(g->markers.begin(), g->markers.end(), markers) == g->markers.end()) {
      g->markers.push_back(markers);
    }
  }
  if (mismatches > 0)
    rc = 1;
  std::printf("check instructions equal whole= on %zu of %zu cycle lines\n", n - mismatches,
              cycles.size());
  for (const Group& g : groups) {
    std::string m;
    for (std::uint64_t v : g.markers) {
      if (!m.empty())
        m += ',';
      m += std::to_string(v);
    }
    std::printf(
        "check %s %s region (begin marker to end marker) = whole + %s instructions on "
        "%zu cycles\n",
        g.preset.c_str(), g.scheme.c_str(), m.c_str(), g.count);
  }
  auto report = [&](const char* what, const Group& g, std::size_t k) {
    const CycleLine& c = cycles[k];
    const Counters& w = regions[k].whole;
    const std::uint64_t cy = w.cycles(model.refill);
    const std::uint64_t cy3 = w.cycles(3);
    const double t = static_cast<double>(cy) / clock_mhz;
    const double t3 = static_cast<double>(cy3) / clock_mhz;
    std::printf(
        "%s %s %s case=%s/%s instructions=%llu cycles=%llu time_us=%.1f headroom=%.1f%% "
        "(of %.0f us at %.0f MHz; P=3: cycles=%llu time_us=%.1f headroom=%.1f%%)\n",
        what, g.preset.c_str(), g.scheme.c_str(), c.motion.c_str(), c.arrival.c_str(),
        static_cast<unsigned long long>(w.insns), static_cast<unsigned long long>(cy), t,
        100.0 * (1.0 - t / period_us), period_us, clock_mhz, static_cast<unsigned long long>(cy3),
        t3, 100.0 * (1.0 - t3 / period_us));
  };
  for (const Group& g : groups) {
    report("worst", g, g.worst);
    if (g.worst_whole != g.worst)
      report("worst-instructions", g, g.worst_whole);
    std::string label = g.preset;
    label += ' ';
    label += g.scheme;
    label += ' ';
    label += cycles[g.worst].motion;
    label += '/';
    label += cycles[g.worst].arrival;
    print_mix(label.c_str(), regions[g.worst].whole, model);
  }
  // With --symbols: the instructions per function of each scheme's worst cycle by instructions,
  // largest first; they add up to its whole= count.
  for (const Group& g : groups) {
    const Region& r = regions[g.worst_whole];
    const CycleLine& c = cycles[g.worst_whole];
    std::vector<std::pair<std::uint64_t, std::size_t>> list;
    for (std::size_t k = 0; k < r.function_insns.size(); ++k) {
      if (r.function_insns[k] > 0)
        list.emplace_back(r.function_insns[k], k);
    }
    std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first > y.first : x.second < y.second;
    });
    for (const auto& [count, k] : list) {
      std::printf("profile %s %s case=%s/%s instructions=%llu function %s\n", g.preset.c_str(),
                  g.scheme.c_str(), c.motion.c_str(), c.arrival.c_str(),
                  static_cast<unsigned long long>(count), functions.name(k).c_str());
    }
  }
  return rc;
}

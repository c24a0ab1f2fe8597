// SPDX-License-Identifier: Apache-2.0
#pragma once
// The coefficient engine's instruction set and its one program (C++14,
// built at compile time). The HLS model interprets it
// (coefficient_engine.hpp) and the RTL engine (rtl/atmd_coefficient_engine.sv)
// executes the same words from a ROM generated from this table
// (rtl/generated/atmd_coefficient_rom.sv, by `atmd rtl-generate`), so the two
// agree by construction on the order of every rounding. The program is the
// slow path of the structured model (coefficients.hpp, chain_model.hpp,
// stability_guard.hpp, scheduler.hpp) written out operation by operation;
// tests/hls_coefficient_engine_test.cpp requires the same bits from both.
//
// Machine: one multiplier, one accumulator, one reciprocal unit, 128
// operands of the slow format S (Q20.44):
//   0..15   constants (kConstants)        16..47 inputs (fe, configuration)
//   48..127 scratch registers (never read before written: tested)
// MUL:  p1 = S(A B) (round half up, saturate); p = neg ? S(-p1) : p1, then
//   kWrite R[d] = p        kLoad acc = p       kLoadNeg acc = -p
//   kAdd   acc += p        kSub  acc -= p
//   kStoreAdd R[d] = acc = S(acc + p)          kStoreSub R[d] = acc = S(acc - p)
//   The accumulator is exact (72 bits), so S(a + b - c) rounds once, as in
//   the structured code; chained stores model nested saturating adds.
// RECIP / RECIP_SIGNED: R[d] = 1/A (reciprocal.hpp; a bad input is flagged).
// QUANT_COEF: R[d] = S(T(A B)), the exact product rounded once to the
//   low-pass coefficient format T = lpf_coef_t (mode 0; as the structured code
//   assigns a1, a2) or to the integrator's pole_t (mode 1).
// BRANCH_GT / BRANCH_LE: if A > B (A <= B) go to target.
// BRANCH_CFG: if configuration bit a is set (neg: clear) go to target.
// JUMP, HALT. One instruction per clock in the RTL.
#include <stdint.h>

namespace atmd_hls {
namespace engine {

enum Op {
  kOpMul = 0,
  kOpRecip = 1,
  kOpRecipSigned = 2,
  kOpQuantCoef = 3,
  kOpBranchGt = 4,
  kOpBranchLe = 5,
  kOpBranchCfg = 6,
  kOpJump = 7,
  kOpHalt = 8
};

enum Mode { kWrite = 0, kLoad = 1, kLoadNeg = 2, kAdd = 3, kSub = 4, kStoreAdd = 5, kStoreSub = 6 };

// Configuration bits BRANCH_CFG can test.
enum CfgBit { kCfgPosition = 0, kCfgRelative = 1, kCfgVcm = 2, kCfgChain = 3 };

// Constants, as n / d (rounded to nearest in S) or sqrt(2).
enum Const {
  kZero = 0,
  kOne,
  kTwo,
  kThree,
  kFour,
  kSix,
  kHalf,
  kThird,
  kSixth,
  kTwelfthHalf,  // 1/24
  kR120,
  kR720,
  kTwoFifteenths,
  kR50,
  kSqrt2,
  kIterations,  // the guard's bisection count
  kConstCount
};
struct ConstDef {
  int64_t n, d;  // d == 0: sqrt(2)
};
const ConstDef kConstants[kConstCount] = {{0, 1},  {1, 1},  {2, 1}, {3, 1},  {4, 1},   {6, 1},
                                          {1, 2},  {1, 3},  {1, 6}, {1, 24}, {1, 120}, {1, 720},
                                          {2, 15}, {1, 50}, {0, 0}, {24, 1}};

// Inputs: the frequency, the configuration's slow-format fields
// (kTheta0..kSigma, in the RTL's input banks) and the tuner's learned
// correction at fe (kCorrStiff, kCorrBeta: hls/tuner.hpp's table interpolated
// at fe and slewed by the core, atmd_core.hpp). The correction is Q20.44 like
// every operand: the stiffness added to the design stiffness in gamma_n
// units ([N/m] Cx), the beta added to eq. 9 in beta_n units ([Ns/m] w0 Cx).
// Zero leaves every bit of the design set as without it.
enum Input {
  kFe = 16,
  kTheta0,
  kThetaLat,
  kWac,
  kK2,
  kM2,
  kFaInv2,
  kBeta0,
  kBeta1,
  kBeta2,
  kBeta3,
  kBetaCenter,
  kAmpDc,
  kTau,
  kBemf,
  kHpfX,
  kLead,
  kLag,
  kKMin,
  kKMax,
  kM1,
  kC1,
  kK1,
  kC2,
  kSigma,
  kCorrStiff,  // tuner correction: stiffness [gamma_n units]
  kCorrBeta,   // tuner correction: beta [beta_n units]
  kInputEnd
};
// The configuration inputs are kFe + 1 .. kCfgInputEnd - 1 (the RTL's banks).
const int kCfgInputEnd = kCorrStiff;

// Scratch registers; the first ones hold the results.
enum Reg {
  kOutK = 48,
  kOutB0,
  kOutB1,
  kOutB2,
  kOutA1,
  kOutA2,
  kOutPole,
  kOutGamma,
  kOutAlpha,
  kOutBetaReq,
  kOutBeta,
  kOutBetaMin,
  kOutClamped,   // 0 or 1
  kOutFeasible,  // 0 or 1
  kOutGp,
  kOutGv,
  kWn,  // working registers from here
  kInvW,
  kU,
  kHalfTheta,
  kTheta,
  kW2,
  kSqK,
  kS2K,
  kT0,
  kT1,
  kT2,
  kT3,
  kT4,
  kT5,
  kT6,
  kT7,
  // guard
  kHi,
  kLo,
  kMid,
  kSpan,
  kInvA4,
  kCount,
  kMa,
  kCb,
  kKg,
  kA0,
  kA1g,
  kA2g,
  kA3g,
  kA4g,
  kPw1,
  kPw2,
  kPw3,
  kPw4,
  kMn0,
  kMn1,
  kMn2,
  kMn3,
  kP0,
  kP1,
  kP2,
  kP3,
  kH2,
  kH3,
  kHurwitz,  // 0 or 1
  kStiff,
  kGc2,  // the guard's c2: c2_n, less a negative learned beta
  // complex pairs (re, im)
  kZre,
  kZim,
  kZi2re,
  kZi2im,
  kXre,  // generic complex temporaries
  kXim,
  kYre,
  kYim,
  kLpfRe,
  kLpfIm,
  kSensRe,
  kSensIm,
  kIntRe,
  kIntIm,
  kRegEnd
};

const int kRegisters = 128;
static_assert(int(kInputEnd) <= int(kOutK) && int(kRegEnd) <= kRegisters, "operand space");
const int kProgramMax = 512;
const int kLabelsMax = 64;

struct Instr {
  uint8_t op, mode, neg, dst, a, b;
  uint16_t target;
};

struct Program {
  Instr code[kProgramMax];
  int size;
};

// A minimal assembler for the constexpr build: registers by number, labels
// resolved at the end.
struct Asm {
  Program p;
  int label_at[kLabelsMax];
  int labels;
  constexpr Asm() : p(), label_at(), labels(0) {}
  constexpr void emit(int op, int mode, int neg, int d, int a, int b, int target) {
    Instr& i = p.code[p.size++];
    i.op = static_cast<uint8_t>(op);
    i.mode = static_cast<uint8_t>(mode);
    i.neg = static_cast<uint8_t>(neg);
    i.dst = static_cast<uint8_t>(d);
    i.a = static_cast<uint8_t>(a);
    i.b = static_cast<uint8_t>(b);
    i.target = static_cast<uint16_t>(target);
  }
  constexpr int label() { return labels++; }
  constexpr void bind(int l) { label_at[l] = p.size; }
  // Products and sums
  constexpr void mul(int d, int a, int b) { emit(kOpMul, kWrite, 0, d, a, b, 0); }
  constexpr void mul_neg(int d, int a, int b) { emit(kOpMul, kWrite, 1, d, a, b, 0); }
  constexpr void mov(int d, int a) { mul(d, a, kOne); }
  constexpr void neg(int d, int a) { mul_neg(d, a, kOne); }
  constexpr void load(int a, int b = kOne) { emit(kOpMul, kLoad, 0, 0, a, b, 0); }
  constexpr void load_neg(int a, int b = kOne) { emit(kOpMul, kLoadNeg, 0, 0, a, b, 0); }
  constexpr void add(int a, int b = kOne) { emit(kOpMul, kAdd, 0, 0, a, b, 0); }
  constexpr void sub(int a, int b = kOne) { emit(kOpMul, kSub, 0, 0, a, b, 0); }
  constexpr void store_add(int d, int a, int b = kOne) { emit(kOpMul, kStoreAdd, 0, d, a, b, 0); }
  constexpr void store_sub(int d, int a, int b = kOne) { emit(kOpMul, kStoreSub, 0, d, a, b, 0); }
  constexpr void recip(int d, int a) { emit(kOpRecip, kWrite, 0, d, a, 0, 0); }
  constexpr void recip_signed(int d, int a) { emit(kOpRecipSigned, kWrite, 0, d, a, 0, 0); }
  constexpr void quant_coef(int d, int a, int b = kOne) { emit(kOpQuantCoef, 0, 0, d, a, b, 0); }
  constexpr void quant_pole(int d, int a) { emit(kOpQuantCoef, 1, 0, d, a, kOne, 0); }
  // Control
  constexpr void branch_gt(int a, int b, int l) { emit(kOpBranchGt, 0, 0, 0, a, b, l); }
  constexpr void branch_le(int a, int b, int l) { emit(kOpBranchLe, 0, 0, 0, a, b, l); }
  constexpr void branch_cfg(int bit, bool set, int l) {
    emit(kOpBranchCfg, 0, set ? 0 : 1, 0, bit, 0, l);
  }
  constexpr void jump(int l) { emit(kOpJump, 0, 0, 0, 0, 0, l); }
  constexpr void halt() { emit(kOpHalt, 0, 0, 0, 0, 0, 0); }
  // Complex arithmetic on register pairs (d distinct from x and y).
  constexpr void cmul(int dre, int dim, int xre, int xim, int yre, int yim) {
    load(xre, yre);
    store_sub(dre, xim, yim);
    load(xre, yim);
    store_add(dim, xim, yre);
  }
  constexpr void cscale(int dre, int dim, int xre, int xim, int k) {
    mul(dre, xre, k);
    mul(dim, xim, k);
  }
  // a / b = a conj(b) / |b|^2; uses kT6, kT7 and (dre, dim) as scratch.
  constexpr void cdiv(int dre, int dim, int are, int aim, int bre, int bim) {
    load(bre, bre);
    store_add(kT6, bim, bim);
    recip(kT6, kT6);
    neg(kT7, bim);
    load(are, bre);
    store_sub(dre, aim, kT7);
    load(are, kT7);
    store_add(dim, aim, bre);
    mul(dre, dre, kT6);
    mul(dim, dim, kT6);
  }
  // cos x + j sin x to x^5 (slow_math.hpp's expj_small); uses kT0..kT3.
  constexpr void expj_small(int dre, int dim, int x) {
    mul(kT0, x, x);      // x2
    mul(kT1, kT0, x);    // x3
    mul(kT2, kT0, kT0);  // x4
    mul(kT3, kT1, kT0);  // x5
    load(kOne);
    sub(kT0, kHalf);
    store_add(dre, kT2, kTwelfthHalf);
    load(x);
    sub(kT1, kSixth);
    store_add(dim, kT3, kR120);
  }
  // The hold's (1 - e^{-jx}) / (jx) (slow_math.hpp's hold_gain); uses kT0..kT3.
  constexpr void hold_gain(int dre, int dim, int x) {
    mul(kT0, x, x);      // x2
    mul(kT1, kT0, kT0);  // x4
    mul(kT2, kT0, x);    // x3
    mul(kT3, kT1, x);    // x5
    load(kOne);
    sub(kT0, kSixth);
    store_add(dre, kT1, kR120);
    load_neg(x, kHalf);
    add(kT2, kTwelfthHalf);
    store_sub(dim, kT3, kR720);
  }
  constexpr void finish() {
    for (int k = 0; k < p.size; ++k) {
      const int op = p.code[k].op;
      if (op == kOpBranchGt || op == kOpBranchLe || op == kOpBranchCfg || op == kOpJump)
        p.code[k].target = static_cast<uint16_t>(label_at[p.code[k].target]);
    }
  }
};

// The guard's eq. 5 denominator for beta in register `beta` (stability_guard.hpp's
// guard_denominator), then its Hurwitz test with decay margin into kHurwitz
// (guard_hurwitz). kInvA4, kPw1..kPw4 ((-sigma)^k, rounded as the structured
// loop rounds them) are set before.
constexpr void emit_denominator(Asm& s, int beta) {
  const int fin = s.label(), abs_ = s.label();
  s.load(kM2);
  s.store_add(kMa, kOutAlpha);
  s.load(kGc2);
  s.store_add(kCb, beta);
  s.load(kK2);
  s.store_add(kKg, kOutGamma);
  s.mul(kA0, kK1, kKg);
  s.load(kC1, kKg);
  s.store_add(kA1g, kK1, kCb);
  s.branch_cfg(kCfgRelative, false, abs_);
  s.load(kM1, kKg);
  s.add(kC1, kCb);
  s.add(kK1, kMa);
  s.store_add(kA2g, kM2, kKg);
  s.load(kM1, kCb);
  s.add(kC1, kMa);
  s.store_add(kA3g, kM2, kCb);
  s.load(kM1, kMa);
  s.store_add(kA4g, kM2, kOutAlpha);
  s.jump(fin);
  s.bind(abs_);
  s.load(kM1, kKg);
  s.add(kC1, kCb);
  s.add(kK1, kMa);
  s.store_add(kA2g, kM2, kK2);
  s.load(kM1, kCb);
  s.add(kC1, kMa);
  s.store_add(kA3g, kM2, kGc2);
  s.mul(kA4g, kM1, kMa);
  s.bind(fin);
}

constexpr void emit_hurwitz(Asm& s) {
  const int no = s.label(), fin = s.label();
  s.mul(kMn0, kA0, kInvA4);
  s.mul(kMn1, kA1g, kInvA4);
  s.mul(kMn2, kA2g, kInvA4);
  s.mul(kMn3, kA3g, kInvA4);
  // p_k = sum_i m_i C(i,k) (-sigma)^(i-k), m_4 = 1; each sum saturates per
  // term (the structured accumulator is S). S(m 1) = m and S(x 1) = x, so
  // unit factors are left out: the same bits.
  s.load(kMn0);
  s.store_add(kP0, kMn1, kPw1);
  s.store_add(kP0, kMn2, kPw2);
  s.store_add(kP0, kMn3, kPw3);
  s.store_add(kP0, kOne, kPw4);
  s.load(kMn1);
  s.mul(kT0, kMn2, kTwo);
  s.store_add(kP1, kT0, kPw1);
  s.mul(kT0, kMn3, kThree);
  s.store_add(kP1, kT0, kPw2);
  s.store_add(kP1, kFour, kPw3);
  s.load(kMn2);
  s.mul(kT0, kMn3, kThree);
  s.store_add(kP2, kT0, kPw1);
  s.store_add(kP2, kSix, kPw2);
  s.load(kMn3);
  s.store_add(kP3, kFour, kPw1);
  // p_4 = 1 > 0
  s.branch_le(kP0, kZero, no);
  s.branch_le(kP1, kZero, no);
  s.branch_le(kP2, kZero, no);
  s.branch_le(kP3, kZero, no);
  s.load(kP3, kP2);
  s.store_sub(kH2, kP1);  // S(p4 p1) = p1
  s.branch_le(kH2, kZero, no);
  s.mul(kT0, kP3, kP3);
  s.load(kH2, kP1);
  s.store_sub(kH3, kT0, kP0);
  s.branch_le(kH3, kZero, no);
  s.mov(kHurwitz, kOne);
  s.jump(fin);
  s.bind(no);
  s.mov(kHurwitz, kZero);
  s.bind(fin);
}

constexpr Program build_program() {
  Asm s;
  // --- low-pass design (coefficients.hpp) ---
  s.mul(kWn, kFe, kR50);
  s.recip(kInvW, kWn);
  s.load(kLead, kInvW);
  s.store_sub(kU, kLag, kWn);
  s.mov(kOutK, kKMax);
  s.mul(kTheta, kWn, kTheta0);
  {
    const int skip = s.label(), no_lo = s.label(), no_hi = s.label();
    s.branch_le(kU, kZero, skip);
    s.mul(kHalfTheta, kTheta, kHalf);
    // tan_small
    s.mul(kT0, kHalfTheta, kHalfTheta);
    s.mul(kT1, kT0, kHalfTheta);
    s.mul(kT2, kT1, kT0);
    s.load(kHalfTheta);
    s.add(kT1, kThird);
    s.store_add(kT3, kT2, kTwoFifteenths);
    s.recip(kT4, kU);
    s.mul(kOutK, kT3, kT4);
    s.branch_le(kKMin, kOutK, no_lo);  // K < k_min ?
    s.mov(kOutK, kKMin);
    s.bind(no_lo);
    s.branch_le(kOutK, kKMax, no_hi);  // K > k_max ?
    s.mov(kOutK, kKMax);
    s.bind(no_hi);
    s.bind(skip);
  }
  s.mul(kSqK, kOutK, kOutK);
  s.mul(kS2K, kSqrt2, kOutK);
  s.load(kOne);
  s.add(kS2K);
  s.store_add(kT0, kSqK);
  s.recip(kT1, kT0);  // n
  s.mul(kOutB0, kSqK, kT1);
  s.mul(kOutB1, kOutB0, kTwo);
  s.mov(kOutB2, kOutB0);
  s.load(kSqK);
  s.store_sub(kT0, kOne);
  s.mul(kT0, kT0, kTwo);
  s.quant_coef(kOutA1, kT0, kT1);
  s.load(kOne);
  s.sub(kS2K);
  s.store_add(kT0, kSqK);
  s.quant_coef(kOutA2, kT0, kT1);
  // --- integrator pole exp(-hpf_x) to x^4 ---
  s.mul(kT0, kHpfX, kHpfX);
  s.mul(kT1, kT0, kHpfX);
  s.mul(kT2, kT0, kT0);
  s.load(kOne);
  s.sub(kHpfX);
  s.add(kT0, kHalf);
  s.sub(kT1, kSixth);
  s.store_add(kOutPole, kT2, kTwelfthHalf);
  // --- design gains (scheduler.hpp) ---
  s.mul(kW2, kWn, kWn);
  s.mov(kOutGamma, kZero);
  s.mov(kOutAlpha, kZero);
  {
    const int accel = s.label(), done = s.label();
    s.branch_cfg(kCfgPosition, false, accel);
    s.mul(kT0, kFe, kFe);
    s.mul(kT0, kT0, kFaInv2);
    s.load(kT0);
    s.store_sub(kT0, kOne);
    s.load(kK2, kT0);
    s.store_add(kOutGamma, kCorrStiff);  // + the learned stiffness
    s.jump(done);
    s.bind(accel);
    s.recip(kT0, kW2);
    s.load(kK2);
    s.store_sub(kT2, kCorrStiff);  // (k2 - learned stiffness) / w^2
    s.load(kT2, kT0);
    s.store_sub(kOutAlpha, kM2);
    s.bind(done);
  }
  s.load(kFe);
  s.store_sub(kT1, kBetaCenter);  // d
  s.mov(kT0, kBeta3);
  s.load(kT0, kT1);
  s.store_add(kT0, kBeta2);
  s.load(kT0, kT1);
  s.store_add(kT0, kBeta1);
  s.load(kT0, kT1);
  s.add(kCorrBeta);  // + the learned beta, in the same rounding
  s.store_add(kOutBetaReq, kBeta0);
  // --- stability guard (stability_guard.hpp) ---
  {
    const int done = s.label(), bisect = s.label(), loop = s.label(), keep_lo = s.label(),
              next = s.label();
    s.mov(kOutBetaMin, kZero);
    s.mov(kOutFeasible, kZero);
    // A negative learned beta counts as absorber damping in the guard
    // (golden_model/controller/scheduler.cpp): c2 - beta for every c2 below.
    const int model_c2 = s.label();
    s.mov(kGc2, kC2);
    s.branch_le(kZero, kCorrBeta, model_c2);
    s.load(kC2);
    s.store_sub(kGc2, kCorrBeta);
    s.bind(model_c2);
    // (-sigma)^k, each step rounded and then negated (saturating)
    s.neg(kPw1, kSigma);
    s.mul_neg(kPw2, kPw1, kSigma);
    s.mul_neg(kPw3, kPw2, kSigma);
    s.mul_neg(kPw4, kPw3, kSigma);
    s.load(kC1);
    s.store_add(kT0, kGc2);
    s.mul(kSpan, kFour, kT0);
    s.load(kGc2);
    s.store_add(kHi, kSpan);
    s.neg(kT0, kGc2);
    s.load(kT0);
    s.store_sub(kLo, kSpan);
    emit_denominator(s, kHi);
    s.branch_le(kA4g, kZero, done);  // negative effective mass: never stable
    s.recip(kInvA4, kA4g);
    emit_hurwitz(s);
    s.branch_le(kHurwitz, kZero, done);
    s.mov(kOutFeasible, kOne);
    emit_denominator(s, kLo);
    emit_hurwitz(s);
    s.branch_le(kHurwitz, kZero, bisect);
    s.mov(kOutBetaMin, kLo);
    s.jump(done);
    s.bind(bisect);
    s.mov(kCount, kIterations);
    s.bind(loop);
    s.load(kLo);
    s.store_add(kT1, kHi);
    s.mul(kMid, kT1, kHalf);
    emit_denominator(s, kMid);
    emit_hurwitz(s);
    s.branch_le(kHurwitz, kZero, keep_lo);
    s.mov(kHi, kMid);
    s.jump(next);
    s.bind(keep_lo);
    s.mov(kLo, kMid);
    s.bind(next);
    s.load(kCount);
    s.store_sub(kCount, kOne);
    s.branch_gt(kCount, kZero, loop);
    s.mov(kOutBetaMin, kHi);
    s.bind(done);
  }
  s.mov(kOutBeta, kOutBetaReq);
  s.mov(kOutClamped, kZero);
  {
    const int no = s.label();
    s.branch_le(kOutBetaMin, kOutBetaReq, no);  // b < beta_min ?
    s.mov(kOutBeta, kOutBetaMin);
    s.mov(kOutClamped, kOne);
    s.bind(no);
  }
  s.load(kOutGamma);
  s.store_sub(kStiff, kOutAlpha, kW2);
  {
    const int chain = s.label(), alpha = s.label();
    s.branch_cfg(kCfgChain, true, chain);
    s.mov(kOutGv, kOutBeta);
    s.mov(kOutGp, kOutGamma);
    s.branch_cfg(kCfgPosition, false, alpha);
    s.halt();
    s.bind(alpha);
    s.mov(kOutGp, kOutAlpha);
    s.halt();
    s.bind(chain);
  }
  // --- chain model (chain_model.hpp) ---
  s.expj_small(kZre, kZim, kTheta);  // z; z^-1 = (kZre, -kZim)
  s.neg(kZim, kZim);                 // from here (kZre, kZim) is z^-1
  s.cmul(kZi2re, kZi2im, kZre, kZim, kZre, kZim);
  // sensor
  s.load(kWac, kWac);
  s.store_add(kT4, kW2);  // S(w2 + S(wac^2))
  s.recip(kT4, kT4);
  s.mul(kT5, kW2, kWn);
  s.mul_neg(kT5, kT5, kT4);  // k
  s.mul(kSensRe, kT5, kWn);
  s.mul(kSensIm, kT5, kWac);
  // low-pass at z, with the quantized coefficients
  s.load(kOne);
  s.store_add(kXre, kZre);  // 1 + z^-1
  s.mov(kXim, kZim);        // S(0 + im)
  s.cmul(kYre, kYim, kXre, kXim, kXre, kXim);
  s.quant_coef(kT4, kOutB0);
  s.cscale(kXre, kXim, kYre, kYim, kT4);  // num
  s.quant_coef(kT4, kOutA1);
  s.cscale(kYre, kYim, kZre, kZim, kT4);
  s.quant_coef(kT5, kOutA2);
  s.load(kOne);
  s.store_add(kYre, kYre);  // S(1 + re)
  s.load(kZero);
  s.store_add(kYim, kYim);  // S(0 + im)
  s.mul(kT4, kZi2re, kT5);
  s.mul(kT5, kZi2im, kT5);
  s.load(kYre);
  s.store_add(kYre, kT4);
  s.load(kYim);
  s.store_add(kYim, kT5);  // den
  s.cdiv(kLpfRe, kLpfIm, kXre, kXim, kYre, kYim);
  // integrator stage theta0 / (1 - p z^-1), p as the fast path holds it
  s.quant_pole(kT4, kOutPole);
  s.load(kOne);
  s.store_sub(kYre, kT4, kZre);
  s.mul_neg(kYim, kT4, kZim);
  s.cdiv(kIntRe, kIntIm, kTheta0, kZero, kYre, kYim);
  // a, v, x paths into (kSensRe..): a = sensor lpf
  s.cmul(kXre, kXim, kSensRe, kSensIm, kLpfRe, kLpfIm);  // a_path
  s.mov(kSensRe, kXre);
  s.mov(kSensIm, kXim);                                      // a_path kept in kSens
  s.cmul(kLpfRe, kLpfIm, kSensRe, kSensIm, kIntRe, kIntIm);  // v_path in kLpf
  s.cmul(kXre, kXim, kLpfRe, kLpfIm, kIntRe, kIntIm);        // x_path in kX
  // output: hold, latency, current loop; back-EMF into (kP0, kP1)
  s.mul(kT4, kWn, kThetaLat);
  s.neg(kT4, kT4);
  s.expj_small(kYre, kYim, kT4);
  s.hold_gain(kZi2re, kZi2im, kTheta);
  s.cmul(kIntRe, kIntIm, kYre, kYim, kZi2re, kZi2im);  // hold in kInt
  {
    const int no_vcm = s.label(), done = s.label();
    s.branch_cfg(kCfgVcm, false, no_vcm);
    s.mul(kT5, kWn, kTau);  // z_amp = (1, T5)
    s.cdiv(kYre, kYim, kAmpDc, kZero, kOne, kT5);
    s.cmul(kZre, kZim, kIntRe, kIntIm, kYre, kYim);  // output in kZ
    s.mul_neg(kT4, kWn, kBemf);
    s.cdiv(kP0, kP1, kZero, kT4, kOne, kT5);  // back-EMF
    s.jump(done);
    s.bind(no_vcm);
    s.mov(kZre, kIntRe);
    s.mov(kZim, kIntIm);
    s.mov(kP0, kZero);
    s.mov(kP1, kZero);
    s.bind(done);
  }
  // --- realized gains by Cramer's rule (scheduler.hpp) ---
  s.load(kStiff);
  s.store_add(kP2, kP0);  // W.re
  s.load(kWn, kOutBeta);
  s.store_add(kP3, kP1);  // W.im
  {
    const int accel = s.label(), done = s.label();
    s.branch_cfg(kCfgPosition, false, accel);
    s.cmul(kYre, kYim, kXre, kXim, kZre, kZim);  // P
    s.jump(done);
    s.bind(accel);
    s.cmul(kYre, kYim, kSensRe, kSensIm, kZre, kZim);
    s.bind(done);
  }
  s.cmul(kXre, kXim, kLpfRe, kLpfIm, kZre, kZim);  // V
  s.load(kYre, kXim);
  s.store_sub(kT4, kYim, kXre);  // det
  s.recip_signed(kT4, kT4);
  s.load(kP2, kXim);
  s.store_sub(kT5, kP3, kXre);
  s.mul(kOutGp, kT5, kT4);
  s.load(kYre, kP3);
  s.store_sub(kT5, kYim, kP2);
  s.mul(kOutGv, kT5, kT4);
  s.halt();
  s.finish();
  return s.p;
}

constexpr Program kProgram = build_program();

}  // namespace engine
}  // namespace atmd_hls

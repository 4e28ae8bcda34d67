// LAZ item decoders, written from the LAZ specification's description of LASzip's point models.
// Each item keeps the last decoded value and predicts the next from it; what it predicts with
// (return-number contexts, running medians of coordinate differences, GPS-time sequences,
// scanner-channel contexts for LAS 1.4) is what the encoder used, so every choice here must
// follow the format exactly, including the quirks of LASzip's version-3 layered items.
#include "core/io/LazChunk.h"

#include "core/io/ByteOrder.h"
#include "core/io/LasHeader.h"
#include "core/io/LazEntropy.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace trestle::laz
{
namespace
{

std::int32_t wrapAdd(std::int32_t a, std::int32_t b)
{
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}

std::int32_t wrapSub(std::int32_t a, std::int32_t b)
{
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}

std::int32_t wrapMul(std::int32_t a, std::int32_t b)
{
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}

std::uint8_t clampByte(std::int32_t v)
{
  return static_cast<std::uint8_t>(v <= 0 ? 0 : (v >= 255 ? 255 : v));
}

std::uint32_t clearBit0(std::uint32_t v)
{
  return v & ~1u;
}

/// Context maps of the point models, indexed [number of returns][return number].
constexpr std::uint8_t kReturnMap8[8][8] = {
  { 15, 14, 13, 12, 11, 10, 9, 8 }, { 14, 0, 1, 3, 6, 10, 10, 9 },
  { 13, 1, 2, 4, 7, 11, 11, 10 },   { 12, 3, 4, 5, 8, 12, 12, 11 },
  { 11, 6, 7, 8, 9, 13, 13, 12 },   { 10, 10, 11, 12, 13, 14, 14, 13 },
  { 9, 10, 11, 12, 13, 14, 15, 14 }, { 8, 9, 10, 11, 12, 13, 14, 15 },
};
constexpr std::uint8_t kReturnMap6[16][16] = {
  { 0, 1, 2, 3, 4, 5, 3, 4, 4, 5, 5, 5, 5, 5, 5, 5 }, { 1, 0, 1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3 },
  { 2, 1, 2, 4, 4, 4, 4, 4, 4, 4, 4, 3, 3, 3, 3, 3 }, { 3, 3, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4 },
  { 4, 3, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4 }, { 5, 3, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4 },
  { 3, 3, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4 }, { 4, 3, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4 },
  { 4, 3, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4 }, { 5, 3, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4 },
  { 5, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4 }, { 5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 4, 4, 4 },
  { 5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4, 4 }, { 5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4 },
  { 5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5 }, { 5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5 },
};
/// |n - r|, capped at 7 for LAS 1.4 (the 8-context return level).
std::uint32_t returnLevel(std::uint32_t n, std::uint32_t r, std::uint32_t cap)
{
  const std::uint32_t d = n > r ? n - r : r - n;
  return d < cap ? d : cap;
}

/// Models created on first use in a chunk (LASzip creates them lazily and resets them with the
/// chunk): a model is valid when its epoch is the current one.
class ModelBank
{
public:
  ModelBank(std::size_t count, std::uint32_t symbols)
    : models_(count)
    , epoch_(count, 0)
    , symbols_(symbols)
  {
  }
  SymbolModel& get(std::size_t i, std::uint32_t epoch)
  {
    SymbolModel& m = models_[i];
    if (epoch_[i] != epoch)
    {
      if (m.symbols() != symbols_)
        m.setSymbols(symbols_);
      m.init();
      epoch_[i] = epoch;
    }
    return m;
  }

private:
  std::vector<SymbolModel> models_;
  std::vector<std::uint32_t> epoch_;
  std::uint32_t symbols_;
};

// --- Streams and the two directions -----------------------------------------------------------

/// One arithmetic-coded stream of a chunk: the whole chunk for LAS 1.0-1.3 items, one attribute
/// layer for LAS 1.4. `changed` says, when decoding, that the layer carries data (a layer of 0
/// bytes holds a value that never changed in the chunk); when encoding, that a value changed.
struct Stream
{
  ArithmeticDecoder dec;
  ArithmeticEncoder enc;
  std::vector<std::uint8_t> out;
  std::uint32_t bytes = 0;
  bool changed = false;

  void startDecoding(const std::uint8_t* data)
  {
    changed = bytes > 0;
    if (changed)
      dec.init(data, bytes);
    else
      dec.clear();
  }
  void startEncoding()
  {
    enc.init(out);
    changed = false;
  }
  bool bad() const { return changed && (dec.overrun() > 0 || dec.broken()); }
};

/// The model code below is written once for both directions: `C::symbol` decodes into `v` or
/// encodes `v`, and so on. Encoding first computes, from the record, the value that decoding
/// would produce, so the state of both sides moves in lockstep.
template <bool Encode>
struct Coder;

template <>
struct Coder<false>
{
  static constexpr bool kEncode = false;
  using Record = std::uint8_t*;
  static void symbol(Stream& s, SymbolModel& m, std::uint32_t& v) { v = s.dec.decodeSymbol(m); }
  static void integer(Stream& s, IntegerCoder& ic, std::int32_t pred, std::int32_t& v,
                      std::uint32_t context = 0)
  {
    v = ic.decompress(s.dec, pred, context);
  }
  static void raw32(Stream& s, std::uint32_t& v) { v = s.dec.readInt(); }
  /// Whether a layer is coded: when decoding, only if it carries data.
  static bool coded(const Stream& s) { return s.changed; }
};

template <>
struct Coder<true>
{
  static constexpr bool kEncode = true;
  using Record = const std::uint8_t*;
  static void symbol(Stream& s, SymbolModel& m, std::uint32_t& v) { s.enc.encodeSymbol(m, v); }
  static void integer(Stream& s, IntegerCoder& ic, std::int32_t pred, std::int32_t& v,
                      std::uint32_t context = 0)
  {
    ic.compress(s.enc, pred, v, context);
  }
  static void raw32(Stream& s, std::uint32_t& v) { s.enc.writeInt(v); }
  static bool coded(const Stream&) { return true; }
};

bool fits32(std::int64_t v)
{
  return v == static_cast<std::int64_t>(static_cast<std::int32_t>(v));
}

// --- GPS time: sequences of equally spaced times, up to four interleaved ---------------------

struct GpsTimeState
{
  bool v2; ///< gpstime11 v2 codes "unchanged"; the LAS 1.4 model knows from a flag instead
  SymbolModel multi, zeroDiff;
  IntegerCoder ic{ 32, 9 };
  std::uint32_t last = 0, next = 0;
  std::array<std::uint64_t, 4> time{};
  std::array<std::int32_t, 4> diff{};
  std::array<std::int32_t, 4> extreme{};

  static constexpr std::int32_t kMulti = 500, kMinus = -10;
  static constexpr std::uint32_t kDiffCodes = kMulti - kMinus + 1; // 0..510: multiples of a diff

  explicit GpsTimeState(bool isV2)
    : v2(isV2)
    , multi(isV2 ? 516 : 515)
    , zeroDiff(isV2 ? 6 : 5)
  {
  }

  void init(std::uint64_t first)
  {
    last = next = 0;
    diff = {};
    extreme = {};
    time = { first, 0, 0, 0 };
    multi.init();
    zeroDiff.init();
    ic.init();
  }

  std::uint64_t current() const { return time[last]; }

  template <class C>
  void newSequence(Stream& s, std::uint64_t target)
  {
    next = (next + 1) & 3;
    std::int32_t high = static_cast<std::int32_t>(target >> 32);
    C::integer(s, ic, static_cast<std::int32_t>(time[last] >> 32), high, 8);
    std::uint32_t low = static_cast<std::uint32_t>(target);
    C::raw32(s, low);
    time[next] = (std::uint64_t{ static_cast<std::uint32_t>(high) } << 32) | low;
    last = next;
    diff[last] = 0;
    extreme[last] = 0;
  }

  void countExtreme(std::int32_t d)
  {
    if (++extreme[last] > 3)
    {
      diff[last] = d;
      extreme[last] = 0;
    }
  }

  /// The sequence (1-3 on from the current one) that `target` continues within 32 bits, or 0.
  std::uint32_t otherSequence(std::uint64_t target) const
  {
    for (std::uint32_t i = 1; i < 4; ++i)
      if (fits32(static_cast<std::int64_t>(target - time[(last + i) & 3])))
        return i;
    return 0;
  }

  /// Decodes the next time into current(), or encodes `target`.
  template <class C>
  void code(Stream& s, std::uint64_t target)
  {
    const std::uint32_t full = v2 ? kDiffCodes + 1 : kDiffCodes;
    // A switch to another sequence codes again; a valid stream switches once, a corrupt one is
    // stopped after a few.
    for (int guard = 0; guard < 8; ++guard)
    {
      const std::int64_t delta = static_cast<std::int64_t>(target - time[last]);
      std::int32_t d = static_cast<std::int32_t>(delta);
      if (diff[last] == 0)
      {
        std::uint32_t code = 0; // 0 a 32-bit difference, 1 a new sequence, 2-4 a switch
        std::uint32_t sym = 0;
        if constexpr (C::kEncode)
        {
          if (!fits32(delta))
          {
            const std::uint32_t other = otherSequence(target);
            code = other ? other + 1 : 1;
          }
          sym = v2 ? (target == time[last] ? 0 : code + 1) : code;
        }
        C::symbol(s, zeroDiff, sym);
        if (v2)
        {
          if (sym == 0)
            return; // unchanged
          code = sym - 1;
        }
        else
          code = sym;
        if (code == 0)
        {
          C::integer(s, ic, 0, d, 0);
          diff[last] = d;
          time[last] += static_cast<std::uint64_t>(static_cast<std::int64_t>(d));
          extreme[last] = 0;
        }
        else if (code == 1)
          newSequence<C>(s, target);
        else
        {
          last = (last + code - 1) & 3;
          continue;
        }
        return;
      }
      std::uint32_t code = 0;
      if constexpr (C::kEncode)
      {
        if (v2 && target == time[last])
          code = kDiffCodes; // unchanged
        else if (fits32(delta))
        {
          float f = static_cast<float>(d) / static_cast<float>(diff[last]);
          f = std::clamp(f, -1e9f, 1e9f);
          const auto m = static_cast<std::int32_t>(f >= 0 ? f + 0.5f : f - 0.5f);
          if (m > 0)
            code = static_cast<std::uint32_t>(std::min(m, kMulti));
          else if (m < 0)
            code = static_cast<std::uint32_t>(kMulti - std::max(m, kMinus));
          else
            code = 0;
        }
        else
          code = full + otherSequence(target);
      }
      C::symbol(s, multi, code);
      if (code == 1)
      {
        C::integer(s, ic, diff[last], d, 1);
        time[last] += static_cast<std::uint64_t>(static_cast<std::int64_t>(d));
        extreme[last] = 0;
        return;
      }
      if (code < kDiffCodes)
      {
        if (code == 0)
        {
          C::integer(s, ic, 0, d, 7);
          countExtreme(d);
        }
        else if (code < static_cast<std::uint32_t>(kMulti))
          C::integer(s, ic, wrapMul(static_cast<std::int32_t>(code), diff[last]), d,
                     code < 10 ? 2 : 3);
        else if (code == static_cast<std::uint32_t>(kMulti))
        {
          C::integer(s, ic, wrapMul(kMulti, diff[last]), d, 4);
          countExtreme(d);
        }
        else
        {
          const std::int32_t m = kMulti - static_cast<std::int32_t>(code);
          if (m > kMinus)
            C::integer(s, ic, wrapMul(m, diff[last]), d, 5);
          else
          {
            C::integer(s, ic, wrapMul(kMinus, diff[last]), d, 6);
            countExtreme(d);
          }
        }
        time[last] += static_cast<std::uint64_t>(static_cast<std::int64_t>(d));
        return;
      }
      if (v2 && code == kDiffCodes)
        return; // unchanged
      if (code == full)
      {
        newSequence<C>(s, target);
        return;
      }
      last = (last + code - full) & 3;
    }
  }
};

// --- RGB: byte-wise differences, green and blue predicted from red's change -------------------

struct RgbModels
{
  SymbolModel used{ 128 };
  std::array<SymbolModel, 6> diff{ SymbolModel(256), SymbolModel(256), SymbolModel(256),
                                   SymbolModel(256), SymbolModel(256), SymbolModel(256) };
  void init()
  {
    used.init();
    for (auto& m : diff)
      m.init();
  }
};

/// Codes the colour `v` (read when encoding, written when decoding) against `last`.
template <class C>
void codeRgb(Stream& s, RgbModels& m, const std::uint16_t* last, std::uint16_t* v)
{
  auto low = [](std::uint16_t x) { return static_cast<std::int32_t>(x & 0xff); };
  auto high = [](std::uint16_t x) { return static_cast<std::int32_t>(x >> 8); };
  std::uint16_t in[3] = { 0, 0, 0 };
  std::uint32_t sym = 0;
  if constexpr (C::kEncode)
  {
    std::memcpy(in, v, 6);
    for (int k = 0; k < 3; ++k)
    {
      sym |= static_cast<std::uint32_t>(low(last[k]) != low(in[k])) << (2 * k);
      sym |= static_cast<std::uint32_t>(high(last[k]) != high(in[k])) << (2 * k + 1);
    }
    const bool grey = in[0] == in[1] && in[0] == in[2];
    sym |= static_cast<std::uint32_t>(!grey) << 6;
  }
  C::symbol(s, m.used, sym);
  auto fold = [&](int model, std::int32_t pred, std::int32_t actual)
  {
    std::uint32_t c = static_cast<std::uint32_t>(actual - pred) & 0xff;
    C::symbol(s, m.diff[model], c);
    return static_cast<std::uint16_t>((c + static_cast<std::uint32_t>(pred)) & 0xff);
  };
  std::uint16_t r = (sym & 1) ? fold(0, low(last[0]), low(in[0]))
                              : static_cast<std::uint16_t>(low(last[0]));
  r |= (sym & 2) ? static_cast<std::uint16_t>(fold(1, high(last[0]), high(in[0])) << 8)
                 : static_cast<std::uint16_t>(last[0] & 0xff00);
  std::uint16_t g, b;
  if (sym & (1 << 6))
  {
    std::int32_t d = low(r) - low(last[0]);
    g = (sym & 4) ? fold(2, clampByte(d + low(last[1])), low(in[1]))
                  : static_cast<std::uint16_t>(low(last[1]));
    if (sym & 16)
    {
      d = (d + (low(g) - low(last[1]))) / 2;
      b = fold(4, clampByte(d + low(last[2])), low(in[2]));
    }
    else
      b = static_cast<std::uint16_t>(low(last[2]));
    d = high(r) - high(last[0]);
    g |= (sym & 8) ? static_cast<std::uint16_t>(fold(3, clampByte(d + high(last[1])), high(in[1])) << 8)
                   : static_cast<std::uint16_t>(last[1] & 0xff00);
    if (sym & 32)
    {
      d = (d + (high(g) - high(last[1]))) / 2;
      b |= static_cast<std::uint16_t>(fold(5, clampByte(d + high(last[2])), high(in[2])) << 8);
    }
    else
      b |= static_cast<std::uint16_t>(last[2] & 0xff00);
  }
  else
    g = b = r; // grey: all three the same
  v[0] = r;
  v[1] = g;
  v[2] = b;
}

// --- LAS 1.0-1.3 items, one arithmetic stream per chunk ---------------------------------------

class Point10
{
public:
  void init(const std::uint8_t* item)
  {
    for (int i = 0; i < 16; ++i)
    {
      dx_[i].init();
      dy_[i].init();
      lastIntensity_[i] = 0;
    }
    lastHeight_.fill(0);
    changed_.init();
    icIntensity_.init();
    scanAngle_[0].init();
    scanAngle_[1].init();
    icPsid_.init();
    icDx_.init();
    icDy_.init();
    icZ_.init();
    std::memcpy(last_, item, 20);
    last_[12] = last_[13] = 0; // the intensity prediction starts from 0
  }

  template <class C>
  void code(Stream& s, std::uint32_t epoch, typename C::Record item)
  {
    std::uint32_t changed = 0;
    if constexpr (C::kEncode)
    {
      const std::uint32_t m = kReturnMap8[(item[14] >> 3) & 7][item[14] & 7];
      changed = (static_cast<std::uint32_t>(last_[14] != item[14]) << 5) |
                (static_cast<std::uint32_t>(lastIntensity_[m] != loadLittle<std::uint16_t>(item + 12)) << 4) |
                (static_cast<std::uint32_t>(last_[15] != item[15]) << 3) |
                (static_cast<std::uint32_t>(last_[16] != item[16]) << 2) |
                (static_cast<std::uint32_t>(last_[17] != item[17]) << 1) |
                static_cast<std::uint32_t>(loadLittle<std::uint16_t>(last_ + 18) !=
                                           loadLittle<std::uint16_t>(item + 18));
    }
    C::symbol(s, changed_, changed);
    auto byteField = [&](int at, SymbolModel& model)
    {
      std::uint32_t v = C::kEncode ? item[at] : 0;
      C::symbol(s, model, v);
      last_[at] = static_cast<std::uint8_t>(v);
    };
    if (changed & 32)
      byteField(14, bitByte_.get(last_[14], epoch));
    const std::uint32_t r = last_[14] & 7, n = (last_[14] >> 3) & 7;
    const std::uint32_t m = kReturnMap8[n][r], l = returnLevel(n, r, 7);
    if (changed)
    {
      if (changed & 16)
      {
        std::int32_t v = C::kEncode ? loadLittle<std::uint16_t>(item + 12) : 0;
        C::integer(s, icIntensity_, lastIntensity_[m], v, m < 3 ? m : 3);
        lastIntensity_[m] = static_cast<std::uint16_t>(v);
      }
      storeLittle<std::uint16_t>(last_ + 12, lastIntensity_[m]);
      if (changed & 8)
        byteField(15, classification_.get(last_[15], epoch));
      if (changed & 4)
      {
        std::uint32_t v = C::kEncode ? static_cast<std::uint8_t>(item[16] - last_[16]) : 0;
        C::symbol(s, scanAngle_[(last_[14] >> 6) & 1], v);
        last_[16] = static_cast<std::uint8_t>(v + last_[16]);
      }
      if (changed & 2)
        byteField(17, userData_.get(last_[17], epoch));
      if (changed & 1)
      {
        std::int32_t v = C::kEncode ? loadLittle<std::uint16_t>(item + 18) : 0;
        C::integer(s, icPsid_, loadLittle<std::uint16_t>(last_ + 18), v);
        storeLittle<std::uint16_t>(last_ + 18, static_cast<std::uint16_t>(v));
      }
    }
    const std::uint32_t single = n == 1 ? 1 : 0;
    auto coordinateDiff = [&](int at)
    {
      return C::kEncode ? static_cast<std::int32_t>(static_cast<std::uint32_t>(loadLittle<std::int32_t>(item + at)) -
                                                    static_cast<std::uint32_t>(loadLittle<std::int32_t>(last_ + at)))
                        : 0;
    };
    std::int32_t diff = coordinateDiff(0);
    C::integer(s, icDx_, dx_[m].get(), diff, single);
    storeLittle<std::int32_t>(last_, wrapAdd(loadLittle<std::int32_t>(last_), diff));
    dx_[m].add(diff);
    std::uint32_t k = icDx_.k();
    diff = coordinateDiff(4);
    C::integer(s, icDy_, dy_[m].get(), diff, single + (k < 20 ? clearBit0(k) : 20));
    storeLittle<std::int32_t>(last_ + 4, wrapAdd(loadLittle<std::int32_t>(last_ + 4), diff));
    dy_[m].add(diff);
    k = (icDx_.k() + icDy_.k()) / 2;
    std::int32_t z = C::kEncode ? loadLittle<std::int32_t>(item + 8) : 0;
    C::integer(s, icZ_, lastHeight_[l], z, single + (k < 18 ? clearBit0(k) : 18));
    lastHeight_[l] = z;
    storeLittle<std::int32_t>(last_ + 8, z);
    if constexpr (!C::kEncode)
      std::memcpy(item, last_, 20);
  }

private:
  std::uint8_t last_[20] = {};
  std::array<std::uint16_t, 16> lastIntensity_{};
  std::array<StreamingMedian5, 16> dx_, dy_;
  std::array<std::int32_t, 8> lastHeight_{};
  SymbolModel changed_{ 64 };
  IntegerCoder icIntensity_{ 16, 4 }, icPsid_{ 16, 1 }, icDx_{ 32, 2 }, icDy_{ 32, 22 },
    icZ_{ 32, 20 };
  std::array<SymbolModel, 2> scanAngle_{ SymbolModel(256), SymbolModel(256) };
  ModelBank bitByte_{ 256, 256 }, classification_{ 256, 256 }, userData_{ 256, 256 };
};

class Bytes
{
public:
  explicit Bytes(std::size_t n)
    : last_(n)
    , models_(n, SymbolModel(256))
  {
  }
  void init(const std::uint8_t* item)
  {
    std::memcpy(last_.data(), item, last_.size());
    for (auto& m : models_)
      m.init();
  }
  template <class C>
  void code(Stream& s, typename C::Record item)
  {
    for (std::size_t i = 0; i < last_.size(); ++i)
    {
      std::uint32_t v = C::kEncode ? static_cast<std::uint8_t>(item[i] - last_[i]) : 0;
      C::symbol(s, models_[i], v);
      last_[i] = static_cast<std::uint8_t>(last_[i] + v);
      if constexpr (!C::kEncode)
        item[i] = last_[i];
    }
  }

private:
  std::vector<std::uint8_t> last_;
  std::vector<SymbolModel> models_;
};

/// Items 6 (point10), 7 (gpstime11), 8 (rgb12) and 0 (extra bytes), version 2, in record order.
/// A chunk is its first record, raw, and one arithmetic stream for the rest.
class PointwiseChunk
{
public:
  explicit PointwiseChunk(const std::vector<Item>& items)
  {
    std::uint16_t at = 0;
    for (const auto& it : items)
    {
      parts_.push_back({ it.type, at });
      if (it.type == kByte)
        bytes_ = std::make_unique<Bytes>(it.size);
      at = static_cast<std::uint16_t>(at + it.size);
    }
    recordBytes_ = at;
  }

  std::size_t recordBytes() const { return recordBytes_; }

  void decode(const std::uint8_t* data, std::size_t size, std::size_t points, std::uint8_t* out,
              std::size_t stride)
  {
    if (size < recordBytes_)
      throw las::Invalid("is shorter (" + std::to_string(size) + " bytes) than its first point");
    std::memcpy(out, data, recordBytes_);
    start(out);
    if (points <= 1)
      return;
    stream_.bytes = static_cast<std::uint32_t>(size - recordBytes_);
    stream_.startDecoding(data + recordBytes_);
    for (std::size_t i = 1; i < points; ++i)
    {
      codeRecord<Coder<false>>(out + i * stride);
      if (stream_.dec.overrun() > 0 || stream_.dec.broken())
        throw las::Invalid("decodes past its end at point " + std::to_string(i + 1) + " of " +
                           std::to_string(points) + " (the chunk is truncated or corrupt)");
    }
  }

  void encode(const std::uint8_t* records, std::size_t points, std::size_t stride,
              std::vector<std::uint8_t>& out)
  {
    start(records);
    stream_.startEncoding();
    for (std::size_t i = 1; i < points; ++i)
      codeRecord<Coder<true>>(records + i * stride);
    stream_.enc.done();
    out.assign(records, records + recordBytes_);
    out.insert(out.end(), stream_.out.begin(), stream_.out.end());
  }

private:
  void start(const std::uint8_t* first)
  {
    ++epoch_;
    for (const auto& p : parts_)
    {
      const std::uint8_t* item = first + p.offset;
      switch (p.type)
      {
        case kPoint10: point_.init(item); break;
        case kGpsTime11: gps_.init(loadLittle<std::uint64_t>(item)); break;
        case kRgb12:
          std::memcpy(lastRgb_.data(), item, 6);
          rgb_.init();
          break;
        default: bytes_->init(item); break;
      }
    }
  }

  template <class C>
  void codeRecord(typename C::Record rec)
  {
    for (const auto& p : parts_)
    {
      auto item = rec + p.offset;
      switch (p.type)
      {
        case kPoint10: point_.code<C>(stream_, epoch_, item); break;
        case kGpsTime11:
          gps_.code<C>(stream_, C::kEncode ? loadLittle<std::uint64_t>(item) : 0);
          if constexpr (!C::kEncode)
            storeLittle<std::uint64_t>(item, gps_.current());
          break;
        case kRgb12:
        {
          std::array<std::uint16_t, 3> v{};
          if constexpr (C::kEncode)
            std::memcpy(v.data(), item, 6);
          codeRgb<C>(stream_, rgb_, lastRgb_.data(), v.data());
          lastRgb_ = v;
          if constexpr (!C::kEncode)
            std::memcpy(item, v.data(), 6);
          break;
        }
        default: bytes_->code<C>(stream_, item); break;
      }
    }
  }

  struct Part
  {
    std::uint16_t type, offset;
  };
  std::vector<Part> parts_;
  std::size_t recordBytes_ = 0;
  std::uint32_t epoch_ = 0;
  Stream stream_;
  Point10 point_;
  GpsTimeState gps_{ true };
  RgbModels rgb_;
  std::array<std::uint16_t, 3> lastRgb_{};
  std::unique_ptr<Bytes> bytes_;
};

// --- LAS 1.4 items: one stream per attribute layer, models per scanner channel ---------------

/// A point14 record's fields, unpacked.
struct Point14Fields
{
  std::int32_t x = 0, y = 0, z = 0;
  std::uint16_t intensity = 0;
  std::uint32_t returnNumber = 0, returns = 0;
  std::uint32_t classFlags = 0, channel = 0, scanDirection = 0, edge = 0;
  std::uint8_t classification = 0, userData = 0;
  std::int16_t scanAngle = 0;
  std::uint16_t pointSource = 0;
  std::uint64_t gpsTime = 0;
  bool gpsTimeChanged = false;

  void unpack(const std::uint8_t* p)
  {
    x = loadLittle<std::int32_t>(p);
    y = loadLittle<std::int32_t>(p + 4);
    z = loadLittle<std::int32_t>(p + 8);
    intensity = loadLittle<std::uint16_t>(p + 12);
    returnNumber = p[14] & 15;
    returns = p[14] >> 4;
    classFlags = p[15] & 15;
    channel = (p[15] >> 4) & 3;
    scanDirection = (p[15] >> 6) & 1;
    edge = p[15] >> 7;
    classification = p[16];
    userData = p[17];
    scanAngle = loadLittle<std::int16_t>(p + 18);
    pointSource = loadLittle<std::uint16_t>(p + 20);
    gpsTime = loadLittle<std::uint64_t>(p + 22);
  }
  void pack(std::uint8_t* p) const
  {
    storeLittle(p, x);
    storeLittle(p + 4, y);
    storeLittle(p + 8, z);
    storeLittle(p + 12, intensity);
    p[14] = static_cast<std::uint8_t>(returnNumber | (returns << 4));
    p[15] = static_cast<std::uint8_t>(classFlags | (channel << 4) | (scanDirection << 6) |
                                      (edge << 7));
    p[16] = classification;
    p[17] = userData;
    storeLittle(p + 18, scanAngle);
    storeLittle(p + 20, pointSource);
    storeLittle(p + 22, gpsTime);
  }
  std::uint32_t flags() const { return (edge << 5) | (scanDirection << 4) | classFlags; }
};

enum Point14Layer
{
  kXY,
  kZ,
  kClassification,
  kFlags,
  kIntensity,
  kScanAngle,
  kUserData,
  kPointSource,
  kGpsTime,
  kPoint14Layers
};

/// The models of one scanner channel.
struct Point14Context
{
  Point14Fields last;
  std::array<std::uint16_t, 8> lastIntensity{};
  std::array<StreamingMedian5, 12> dx, dy;
  std::array<std::int32_t, 8> lastZ{};
  std::array<SymbolModel, 8> changed{ SymbolModel(128), SymbolModel(128), SymbolModel(128),
                                      SymbolModel(128), SymbolModel(128), SymbolModel(128),
                                      SymbolModel(128), SymbolModel(128) };
  SymbolModel channel{ 3 }, returnNumberSameTime{ 13 };
  ModelBank returns{ 16, 16 }, returnNumber{ 16, 16 };
  ModelBank classification{ 64, 256 }, flags{ 64, 64 }, userData{ 64, 256 };
  IntegerCoder icDx{ 32, 2 }, icDy{ 32, 22 }, icZ{ 32, 20 };
  IntegerCoder icIntensity{ 16, 4 }, icScanAngle{ 16, 2 }, icPointSource{ 16, 1 };
  GpsTimeState gps{ false };
  std::uint32_t epoch = 0;
  bool unused = true;

  void init(const Point14Fields& from, std::uint32_t newEpoch)
  {
    for (auto& m : changed)
      m.init();
    channel.init();
    returnNumberSameTime.init();
    icDx.init();
    icDy.init();
    icZ.init();
    icIntensity.init();
    icScanAngle.init();
    icPointSource.init();
    for (int i = 0; i < 12; ++i)
    {
      dx[i].init();
      dy[i].init();
    }
    lastZ.fill(from.z);
    lastIntensity.fill(from.intensity);
    gps.init(from.gpsTime);
    last = from;
    last.gpsTimeChanged = false;
    epoch = newEpoch;
    unused = false;
  }
};

class Point14
{
public:
  explicit Point14(bool v4)
    : v4_(v4)
  {
  }

  std::array<Stream, kPoint14Layers> layers;

  /// Starts a chunk on its first point; returns the scanner channel, the context of the items
  /// that follow.
  std::uint32_t init(const std::uint8_t* item)
  {
    for (auto& c : contexts_)
      if (c)
        c->unused = true;
    Point14Fields first;
    first.unpack(item);
    current_ = first.channel;
    activate(current_, first);
    return current_;
  }

  /// Codes the next point; returns the context it publishes to the other items.
  template <class C>
  std::uint32_t code(typename C::Record item)
  {
    Point14Fields in;
    if constexpr (C::kEncode)
      in.unpack(item);
    std::uint32_t published = 0;
    const std::uint32_t changed = codeChanges<C>(in, published);
    Point14Context& c = *contexts_[current_];
    const Returns ret = codeReturns<C>(in, c, changed);
    codeCoordinates<C>(in, c, ret);
    codeAttributes<C>(in, c, ret);
    if constexpr (!C::kEncode)
      c.last.pack(item);
    c.last.gpsTimeChanged = ret.timeChanged;
    return v4_ ? current_ : published;
  }

private:
  /// What the coordinate layer says of a point beyond its coordinates: which attributes changed,
  /// and the return contexts its models use.
  struct Returns
  {
    bool sourceChanged, timeChanged, angleChanged;
    std::uint32_t n, r, m, l, cpr;
  };

  /// The change flags (against the last point of the point's channel), coded with the models of
  /// the channel of the last point; a change of channel moves to that channel's context.
  template <class C>
  std::uint32_t codeChanges(const Point14Fields& in, std::uint32_t& published)
  {
    Point14Context* c = contexts_[current_].get();
    Stream& xy = layers[kXY];
    std::uint32_t changed = 0;
    if constexpr (C::kEncode)
    {
      if (in.channel != current_ && (!contexts_[in.channel] || contexts_[in.channel]->unused))
        activate(in.channel, c->last);
      const Point14Fields& l = contexts_[in.channel]->last;
      changed = (static_cast<std::uint32_t>(in.channel != current_) << 6) |
                (static_cast<std::uint32_t>(l.pointSource != in.pointSource) << 5) |
                (static_cast<std::uint32_t>(l.gpsTime != in.gpsTime) << 4) |
                (static_cast<std::uint32_t>(l.scanAngle != in.scanAngle) << 3) |
                (static_cast<std::uint32_t>(l.returns != in.returns) << 2);
      if (in.returnNumber != l.returnNumber)
        changed |= in.returnNumber == (l.returnNumber + 1) % 16    ? 1
                   : in.returnNumber == (l.returnNumber + 15) % 16 ? 2
                                                                   : 3;
    }
    const std::uint32_t lpr = (c->last.returnNumber == 1 ? 1 : 0) +
                              (c->last.returnNumber >= c->last.returns ? 2 : 0) +
                              (c->last.gpsTimeChanged ? 4 : 0);
    C::symbol(xy, c->changed[lpr], changed);
    if (changed & (1 << 6))
    {
      std::uint32_t step = C::kEncode ? (in.channel + 3 - current_) % 4 : 0;
      C::symbol(xy, c->channel, step);
      const std::uint32_t channel = (current_ + step + 1) % 4;
      if (!contexts_[channel] || contexts_[channel]->unused)
        activate(channel, c->last);
      current_ = channel;
      published = channel;
      contexts_[current_]->last.channel = channel;
    }
    return changed;
  }

  template <class C>
  Returns codeReturns(const Point14Fields& in, Point14Context& c, std::uint32_t changed)
  {
    Stream& xy = layers[kXY];
    Point14Fields& p = c.last;
    Returns ret{};
    ret.sourceChanged = changed & (1 << 5);
    ret.timeChanged = changed & (1 << 4);
    ret.angleChanged = changed & (1 << 3);
    const std::uint32_t lastN = p.returns, lastR = p.returnNumber;
    if (changed & (1 << 2))
    {
      std::uint32_t v = in.returns;
      C::symbol(xy, c.returns.get(lastN, c.epoch), v);
      p.returns = v;
    }
    switch (changed & 3)
    {
      case 0: break;
      case 1: p.returnNumber = (lastR + 1) % 16; break;
      case 2: p.returnNumber = (lastR + 15) % 16; break;
      default:
        if (ret.timeChanged)
        {
          std::uint32_t v = in.returnNumber;
          C::symbol(xy, c.returnNumber.get(lastR, c.epoch), v);
          p.returnNumber = v;
        }
        else
        {
          std::uint32_t v = (in.returnNumber + 32 - lastR - 2) % 16;
          C::symbol(xy, c.returnNumberSameTime, v);
          p.returnNumber = (lastR + v + 2) % 16;
        }
        break;
    }
    ret.n = p.returns;
    ret.r = p.returnNumber;
    ret.m = kReturnMap6[ret.n][ret.r];
    ret.l = returnLevel(ret.n, ret.r, 7);
    ret.cpr = (ret.r == 1 ? 2 : 0) + (ret.r >= ret.n ? 1 : 0);
    return ret;
  }

  /// `touch` marks, when encoding, that a layer must be written.
  template <class C>
  void touch(Point14Layer layer, bool differs)
  {
    if constexpr (C::kEncode)
      layers[layer].changed = layers[layer].changed || differs;
  }

  template <class C>
  void codeCoordinates(const Point14Fields& in, Point14Context& c, const Returns& ret)
  {
    Stream& xy = layers[kXY];
    Point14Fields& p = c.last;
    const std::uint32_t single = ret.n == 1 ? 1 : 0;
    const std::uint32_t median = (ret.m << 1) | (ret.timeChanged ? 1 : 0);
    std::int32_t diff = wrapSub(in.x, p.x);
    C::integer(xy, c.icDx, c.dx[median].get(), diff, single);
    p.x = wrapAdd(p.x, diff);
    c.dx[median].add(diff);
    std::uint32_t k = c.icDx.k();
    diff = wrapSub(in.y, p.y);
    C::integer(xy, c.icDy, c.dy[median].get(), diff, single + (k < 20 ? clearBit0(k) : 20));
    p.y = wrapAdd(p.y, diff);
    c.dy[median].add(diff);
    if (C::coded(layers[kZ]))
    {
      k = (c.icDx.k() + c.icDy.k()) / 2;
      std::int32_t z = in.z;
      C::integer(layers[kZ], c.icZ, c.lastZ[ret.l], z, single + (k < 18 ? clearBit0(k) : 18));
      touch<C>(kZ, z != p.z);
      p.z = c.lastZ[ret.l] = z;
    }
  }

  template <class C>
  void codeAttributes(const Point14Fields& in, Point14Context& c, const Returns& ret)
  {
    Point14Fields& p = c.last;
    if (C::coded(layers[kClassification]))
    {
      const std::uint32_t ccc = ((p.classification & 0x1f) << 1) + (ret.cpr == 3 ? 1 : 0);
      std::uint32_t v = in.classification;
      C::symbol(layers[kClassification], c.classification.get(ccc, c.epoch), v);
      touch<C>(kClassification, v != p.classification);
      p.classification = static_cast<std::uint8_t>(v);
    }
    if (C::coded(layers[kFlags]))
    {
      const std::uint32_t lastFlags = p.flags();
      std::uint32_t f = in.flags();
      C::symbol(layers[kFlags], c.flags.get(lastFlags, c.epoch), f);
      touch<C>(kFlags, f != lastFlags);
      p.edge = (f >> 5) & 1;
      p.scanDirection = (f >> 4) & 1;
      p.classFlags = f & 15;
    }
    if (C::coded(layers[kIntensity]))
    {
      const std::uint32_t slot = (ret.cpr << 1) | (ret.timeChanged ? 1 : 0);
      std::int32_t v = in.intensity;
      C::integer(layers[kIntensity], c.icIntensity, c.lastIntensity[slot], v, ret.cpr);
      touch<C>(kIntensity, v != p.intensity);
      p.intensity = c.lastIntensity[slot] = static_cast<std::uint16_t>(v);
    }
    if (C::coded(layers[kScanAngle]) && ret.angleChanged)
    {
      std::int32_t v = in.scanAngle;
      C::integer(layers[kScanAngle], c.icScanAngle, p.scanAngle, v, ret.timeChanged ? 1 : 0);
      touch<C>(kScanAngle, true);
      p.scanAngle = static_cast<std::int16_t>(v);
    }
    if (C::coded(layers[kUserData]))
    {
      std::uint32_t v = in.userData;
      C::symbol(layers[kUserData], c.userData.get(p.userData / 4, c.epoch), v);
      touch<C>(kUserData, v != p.userData);
      p.userData = static_cast<std::uint8_t>(v);
    }
    if (C::coded(layers[kPointSource]) && ret.sourceChanged)
    {
      std::int32_t v = in.pointSource;
      C::integer(layers[kPointSource], c.icPointSource, p.pointSource, v);
      touch<C>(kPointSource, true);
      p.pointSource = static_cast<std::uint16_t>(v);
    }
    if (C::coded(layers[kGpsTime]) && ret.timeChanged)
    {
      c.gps.template code<C>(layers[kGpsTime], in.gpsTime);
      touch<C>(kGpsTime, true);
      p.gpsTime = c.gps.current();
    }
  }

  void activate(std::uint32_t channel, const Point14Fields& from)
  {
    if (!contexts_[channel])
      contexts_[channel] = std::make_unique<Point14Context>();
    contexts_[channel]->init(from, ++epoch_);
  }

  bool v4_;
  std::uint32_t current_ = 0;
  std::uint32_t epoch_ = 0;
  std::array<std::unique_ptr<Point14Context>, 4> contexts_;
};

/// rgb14 / rgbnir14 / byte14: per-channel contexts that follow the point's.
class Tail14
{
public:
  Tail14(std::uint16_t type, std::uint16_t size, bool v4)
    : type_(type)
    , size_(size)
    , v4_(v4)
  {
    layers.resize(type == kRgb14 ? 1 : (type == kRgbNir14 ? 2 : size));
  }

  std::vector<Stream> layers;

  void init(const std::uint8_t* item, std::uint32_t context)
  {
    for (auto& c : contexts_)
      if (c)
        c->unused = true;
    current_ = context;
    activate(current_, item);
  }

  template <class C>
  void code(typename C::Record item, std::uint32_t context)
  {
    // LASzip's version-3 items keep reading the previous channel's last value for one point when
    // they switch to a channel already used in the chunk; version 4 does not. Both are followed.
    std::uint8_t* last = contexts_[current_]->last.data();
    if (current_ != context)
    {
      current_ = context;
      if (!contexts_[current_] || contexts_[current_]->unused)
      {
        activate(current_, last);
        last = contexts_[current_]->last.data();
      }
      else if (v4_)
        last = contexts_[current_]->last.data();
    }
    Context& c = *contexts_[current_];
    if (type_ == kByte14)
    {
      for (std::size_t i = 0; i < size_; ++i)
      {
        if (C::coded(layers[i]))
        {
          std::uint32_t v = C::kEncode ? static_cast<std::uint8_t>(item[i] - last[i]) : 0;
          C::symbol(layers[i], c.bytes.get(i, c.epoch), v);
          if constexpr (C::kEncode)
            layers[i].changed = layers[i].changed || v != 0;
          last[i] = static_cast<std::uint8_t>(last[i] + v);
        }
        if constexpr (!C::kEncode)
          item[i] = last[i];
      }
      return;
    }
    std::uint16_t v[4] = { 0, 0, 0, 0 };
    if constexpr (C::kEncode)
      std::memcpy(v, item, type_ == kRgbNir14 ? 8 : 6);
    if (C::coded(layers[0]))
    {
      std::uint16_t prev[3];
      std::memcpy(prev, last, 6);
      codeRgb<C>(layers[0], c.rgb, prev, v);
      if constexpr (C::kEncode)
        layers[0].changed = layers[0].changed || std::memcmp(prev, v, 6) != 0;
      std::memcpy(last, v, 6);
    }
    else
      std::memcpy(v, last, 6);
    if (type_ == kRgbNir14)
    {
      std::uint8_t* nirLast = v4_ ? c.last.data() : last;
      const auto prev = loadLittle<std::uint16_t>(nirLast + 6);
      if (C::coded(layers[1]))
      {
        const std::uint16_t in = v[3];
        std::uint32_t sym = C::kEncode ? static_cast<std::uint32_t>((in & 0xff) != (prev & 0xff)) |
                                           (static_cast<std::uint32_t>((in >> 8) != (prev >> 8)) << 1)
                                       : 0;
        C::symbol(layers[1], c.nirUsed, sym);
        auto fold = [&](int model, std::uint32_t pred, std::uint32_t actual)
        {
          std::uint32_t d = (actual - pred) & 0xff;
          C::symbol(layers[1], c.nirDiff[model], d);
          return static_cast<std::uint16_t>((d + pred) & 0xff);
        };
        std::uint16_t nir = (sym & 1) ? fold(0, prev & 0xff, in & 0xff)
                                      : static_cast<std::uint16_t>(prev & 0xff);
        nir |= (sym & 2) ? static_cast<std::uint16_t>(fold(1, prev >> 8, in >> 8) << 8)
                         : static_cast<std::uint16_t>(prev & 0xff00);
        if constexpr (C::kEncode)
          layers[1].changed = layers[1].changed || sym != 0;
        storeLittle<std::uint16_t>(nirLast + 6, nir);
        v[3] = nir;
      }
      else
        v[3] = prev;
    }
    if constexpr (!C::kEncode)
      std::memcpy(item, v, type_ == kRgbNir14 ? 8 : 6);
  }

private:
  struct Context
  {
    std::vector<std::uint8_t> last;
    RgbModels rgb;
    SymbolModel nirUsed{ 4 };
    std::array<SymbolModel, 2> nirDiff{ SymbolModel(256), SymbolModel(256) };
    ModelBank bytes;
    std::uint32_t epoch = 0;
    bool unused = true;
    explicit Context(std::size_t size)
      : last(std::max<std::size_t>(size, 8))
      , bytes(size, 256)
    {
    }
  };

  void activate(std::uint32_t channel, const std::uint8_t* from)
  {
    if (!contexts_[channel])
      contexts_[channel] = std::make_unique<Context>(size_);
    Context& c = *contexts_[channel];
    std::memcpy(c.last.data(), from, size_);
    c.rgb.init();
    c.nirUsed.init();
    c.nirDiff[0].init();
    c.nirDiff[1].init();
    c.epoch = ++epoch_;
    c.unused = false;
  }

  std::uint16_t type_, size_;
  bool v4_;
  std::uint32_t current_ = 0, epoch_ = 0;
  std::array<std::unique_ptr<Context>, 4> contexts_;
};

/// Point14 followed by rgb14 / rgbnir14 / byte14, coded in layers. A chunk is its first record,
/// raw, the point count, the byte size of every layer, then the layers.
class LayeredChunk
{
public:
  explicit LayeredChunk(const std::vector<Item>& items)
    : point_(items.front().version >= 4)
  {
    std::uint16_t at = items.front().size;
    for (std::size_t i = 1; i < items.size(); ++i)
    {
      tails_.emplace_back(items[i].type, items[i].size, items[i].version >= 4);
      offsets_.push_back(at);
      at = static_cast<std::uint16_t>(at + items[i].size);
    }
    recordBytes_ = at;
  }

  std::size_t recordBytes() const { return recordBytes_; }

  template <class F>
  void forEachLayer(F&& f)
  {
    for (auto& layer : point_.layers)
      f(layer);
    for (auto& tail : tails_)
      for (auto& layer : tail.layers)
        f(layer);
  }

  void decode(const std::uint8_t* data, std::size_t size, std::size_t points, std::uint8_t* out,
              std::size_t stride)
  {
    if (size < recordBytes_)
      throw las::Invalid("is shorter (" + std::to_string(size) + " bytes) than its first point");
    std::memcpy(out, data, recordBytes_);
    if (points <= 1)
      return;
    std::size_t at = recordBytes_;
    auto u32 = [&]() -> std::uint32_t
    {
      if (size - at < 4)
        throw las::Invalid("ends inside its table of layer sizes");
      const auto v = loadLittle<std::uint32_t>(data + at);
      at += 4;
      return v;
    };
    const std::uint32_t count = u32();
    if (count != points)
      throw las::Invalid("says it holds " + std::to_string(count) +
                         " points where its chunk table gives " + std::to_string(points));
    std::uint64_t total = 0;
    forEachLayer([&](Stream& layer) { total += layer.bytes = u32(); });
    if (total > size - at)
      throw las::Invalid("declares " + std::to_string(total) + " bytes of layers, but only " +
                         std::to_string(size - at) + " follow its layer table");
    forEachLayer(
      [&](Stream& layer)
      {
        layer.startDecoding(data + at);
        at += layer.bytes;
      });
    if (!point_.layers[kXY].changed)
      throw las::Invalid("has no coordinate layer");
    std::uint32_t context = point_.init(out);
    for (std::size_t t = 0; t < tails_.size(); ++t)
      tails_[t].init(out + offsets_[t], context);
    for (std::size_t i = 1; i < points; ++i)
    {
      std::uint8_t* rec = out + i * stride;
      context = point_.code<Coder<false>>(rec);
      for (std::size_t t = 0; t < tails_.size(); ++t)
        tails_[t].code<Coder<false>>(rec + offsets_[t], context);
      if (point_.layers[kXY].bad())
        throw las::Invalid("decodes past its end at point " + std::to_string(i + 1) + " of " +
                           std::to_string(points) + " (the chunk is truncated or corrupt)");
    }
    bool bad = false;
    forEachLayer([&](Stream& layer) { bad = bad || layer.bad(); });
    if (bad)
      throw las::Invalid("has an attribute layer that decodes past its end (corrupt)");
  }

  void encode(const std::uint8_t* records, std::size_t points, std::size_t stride,
              std::vector<std::uint8_t>& out)
  {
    forEachLayer([](Stream& layer) { layer.startEncoding(); });
    std::uint32_t context = point_.init(records);
    for (std::size_t t = 0; t < tails_.size(); ++t)
      tails_[t].init(records + offsets_[t], context);
    for (std::size_t i = 1; i < points; ++i)
    {
      const std::uint8_t* rec = records + i * stride;
      context = point_.code<Coder<true>>(rec);
      for (std::size_t t = 0; t < tails_.size(); ++t)
        tails_[t].code<Coder<true>>(rec + offsets_[t], context);
    }
    point_.layers[kXY].changed = true; // the coordinates are always written
    forEachLayer(
      [](Stream& layer)
      {
        layer.enc.done();
        if (!layer.changed)
          layer.out.clear(); // a value that never changed: the decoder keeps the first one
      });
    out.assign(records, records + recordBytes_);
    auto put32 = [&out](std::uint32_t v)
    {
      std::uint8_t b[4];
      storeLittle(b, v);
      out.insert(out.end(), b, b + 4);
    };
    put32(static_cast<std::uint32_t>(points));
    forEachLayer([&](Stream& layer) { put32(static_cast<std::uint32_t>(layer.out.size())); });
    forEachLayer([&](Stream& layer) { out.insert(out.end(), layer.out.begin(), layer.out.end()); });
  }

private:
  Point14 point_;
  std::vector<Tail14> tails_;
  std::vector<std::uint16_t> offsets_;
  std::size_t recordBytes_ = 0;
};

} // namespace

std::string itemName(const Item& item)
{
  const char* name = "unknown item";
  switch (item.type)
  {
    case kByte: name = "byte"; break;
    case kPoint10: name = "point10"; break;
    case kGpsTime11: name = "gpstime11"; break;
    case kRgb12: name = "rgb12"; break;
    case kWavePacket13: name = "wavepacket13"; break;
    case kPoint14: name = "point14"; break;
    case kRgb14: name = "rgb14"; break;
    case kRgbNir14: name = "rgbnir14"; break;
    case kWavePacket14: name = "wavepacket14"; break;
    case kByte14: name = "byte14"; break;
    default: return "unknown item type " + std::to_string(item.type);
  }
  return std::string(name) + " v" + std::to_string(item.version);
}

bool isLayered(const std::vector<Item>& items)
{
  return !items.empty() && items.front().type == kPoint14;
}

std::string unsupportedReason(const std::vector<Item>& items)
{
  if (items.empty())
    return "lists no point items";
  auto refuse = [](const Item& it, const char* why)
  { return "uses the LASzip item " + itemName(it) + ", " + why; };
  const bool layered = isLayered(items);
  bool seen[16] = {};
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    const Item& it = items[i];
    const std::size_t expected[] = { 0, 0, 0, 0, 0, 0, 20, 8, 6, 29, 30, 6, 8, 29, 0 };
    if (it.type == kWavePacket13 || it.type == kWavePacket14)
      return refuse(it, "waveform data, which Trestle does not decode (point formats 4, 5, 9, 10)");
    if (it.type > kByte14 || (it.type >= 1 && it.type <= 5))
      return refuse(it, "which Trestle does not know");
    if (seen[it.type])
      return refuse(it, "twice");
    seen[it.type] = true;
    if (it.type == kByte || it.type == kByte14)
    {
      if (it.size == 0)
        return refuse(it, "with a size of 0 bytes");
    }
    else if (it.size != expected[it.type])
      return refuse(it, ("with a size of " + std::to_string(it.size) + " bytes instead of " +
                         std::to_string(expected[it.type]))
                          .c_str());
    if ((i == 0) != (it.type == kPoint10 || it.type == kPoint14))
      return refuse(it, "in a position where a point item must come first");
    const bool fourteen = it.type >= kPoint14;
    if (fourteen != layered)
      return refuse(it, "mixed with items of the other LAS generation");
    if (layered && it.version != 3 && it.version != 4)
      return refuse(it, "a compressor version Trestle does not decode (LAS 1.4 items: 3 and 4)");
    if (!layered && it.version != 2)
      return refuse(it, it.version == 1
                          ? "the compressor version of LASzip 1.x, which Trestle does not decode "
                            "(re-compress with a current LASzip or write plain LAS)"
                          : "a compressor version Trestle does not decode (LAS 1.0-1.3 items: 2)");
  }
  return {};
}

/// The chunk coder of an item list, for either direction.
struct ChunkCoders
{
  explicit ChunkCoders(const std::vector<Item>& items)
  {
    if (isLayered(items))
      layered = std::make_unique<LayeredChunk>(items);
    else
      pointwise = std::make_unique<PointwiseChunk>(items);
  }
  std::unique_ptr<PointwiseChunk> pointwise;
  std::unique_ptr<LayeredChunk> layered;
};

struct ChunkDecoder::Impl : ChunkCoders
{
  using ChunkCoders::ChunkCoders;
};

ChunkDecoder::ChunkDecoder(const std::vector<Item>& items)
  : impl_(std::make_unique<Impl>(items))
{
}

ChunkDecoder::~ChunkDecoder() = default;

std::size_t ChunkDecoder::recordBytes() const
{
  return impl_->layered ? impl_->layered->recordBytes() : impl_->pointwise->recordBytes();
}

void ChunkDecoder::decode(const std::uint8_t* data,
                          std::size_t size,
                          std::size_t points,
                          std::uint8_t* records,
                          std::size_t stride)
{
  if (points == 0)
    return;
  if (impl_->layered)
    impl_->layered->decode(data, size, points, records, stride);
  else
    impl_->pointwise->decode(data, size, points, records, stride);
}

struct ChunkEncoder::Impl : ChunkCoders
{
  using ChunkCoders::ChunkCoders;
};

ChunkEncoder::ChunkEncoder(const std::vector<Item>& items)
  : impl_(std::make_unique<Impl>(items))
{
}

ChunkEncoder::~ChunkEncoder() = default;

void ChunkEncoder::encode(const std::uint8_t* records,
                          std::size_t points,
                          std::size_t stride,
                          std::vector<std::uint8_t>& out)
{
  out.clear();
  if (points == 0)
    return;
  if (impl_->layered)
    impl_->layered->encode(records, points, stride, out);
  else
    impl_->pointwise->encode(records, points, stride, out);
}

std::vector<Item> itemsForPointFormat(int format, std::size_t extraBytes)
{
  std::vector<Item> items;
  const bool fourteen = format >= 6;
  if (fourteen)
  {
    items.push_back({ kPoint14, 30, 3 });
    if (format == 7)
      items.push_back({ kRgb14, 6, 3 });
    if (format == 8)
      items.push_back({ kRgbNir14, 8, 3 });
  }
  else
  {
    items.push_back({ kPoint10, 20, 2 });
    if (format == 1 || format == 3)
      items.push_back({ kGpsTime11, 8, 2 });
    if (format == 2 || format == 3)
      items.push_back({ kRgb12, 6, 2 });
  }
  if (extraBytes > 0)
    items.push_back({ fourteen ? kByte14 : kByte, static_cast<std::uint16_t>(extraBytes),
                      static_cast<std::uint16_t>(fourteen ? 3 : 2) });
  return items;
}

} // namespace trestle::laz

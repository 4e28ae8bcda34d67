#pragma once
// The entropy coding of LAZ (LASzip), as the LAZ specification describes it: a 32-bit
// arithmetic coder with adaptive binary and multi-symbol models (an adaptation of Said's
// FastAC), and the integer decompressor that codes a value as a correction to its prediction
// (a bucket k = number of significant bits of the correction, then the bits themselves).
//
// Everything here is header-only and allocation-free on the per-symbol path: a model's tables are
// sized once and re-initialised in place at each chunk. Corrupt input never reads out of bounds:
// bytes past the end of a stream read as 0 and are counted (`overrun()`), and a collapsed interval
// is flagged instead of looping. Internal to core/io.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle::laz
{

inline constexpr std::uint32_t kMinLength = 0x01000000u; ///< renormalise below this interval
inline constexpr std::uint32_t kMaxLength = 0xffffffffu;
inline constexpr int kBitLengthShift = 13;               ///< binary models: probability bits
inline constexpr std::uint32_t kBitMaxCount = 1u << kBitLengthShift;
inline constexpr int kSymbolLengthShift = 15;            ///< multi-symbol models
inline constexpr std::uint32_t kSymbolMaxCount = 1u << kSymbolLengthShift;

/// Adaptive probability of a binary symbol.
struct BitModel
{
  std::uint32_t bit0Prob = 0, bit0Count = 0, bitCount = 0, updateCycle = 0, untilUpdate = 0;

  void init()
  {
    bit0Count = 1;
    bitCount = 2;
    bit0Prob = 1u << (kBitLengthShift - 1);
    updateCycle = untilUpdate = 4;
  }
  void update()
  {
    if ((bitCount += updateCycle) > kBitMaxCount)
    {
      bitCount = (bitCount + 1) >> 1;
      bit0Count = (bit0Count + 1) >> 1;
      if (bit0Count == bitCount)
        ++bitCount;
    }
    const std::uint32_t scale = 0x80000000u / bitCount;
    bit0Prob = (bit0Count * scale) >> (31 - kBitLengthShift);
    updateCycle = (5 * updateCycle) >> 2;
    if (updateCycle > 64)
      updateCycle = 64;
    untilUpdate = updateCycle;
  }
};

/// Adaptive distribution over `symbols` symbols; models of more than 16 symbols keep a lookup
/// table that narrows the search for the decoded symbol.
class SymbolModel
{
public:
  explicit SymbolModel(std::uint32_t symbols = 0)
  {
    if (symbols)
      setSymbols(symbols);
  }

  void setSymbols(std::uint32_t symbols)
  {
    symbols_ = symbols;
    last_ = symbols - 1;
    if (symbols > 16)
    {
      int tableBits = 3;
      while (symbols > (1u << (tableBits + 2)))
        ++tableBits;
      tableSize_ = 1u << tableBits;
      tableShift_ = kSymbolLengthShift - tableBits;
      table_.assign(tableSize_ + 2, 0);
    }
    else
    {
      tableSize_ = tableShift_ = 0;
      table_.clear();
    }
    distribution_.assign(symbols, 0);
    count_.assign(symbols, 0);
  }

  void init()
  {
    totalCount_ = 0;
    updateCycle_ = symbols_;
    for (auto& c : count_)
      c = 1;
    update();
    untilUpdate_ = updateCycle_ = (symbols_ + 6) >> 1;
  }

  void update()
  {
    if ((totalCount_ += updateCycle_) > kSymbolMaxCount)
    {
      totalCount_ = 0;
      for (auto& c : count_)
        totalCount_ += (c = (c + 1) >> 1);
    }
    std::uint32_t sum = 0, s = 0;
    const std::uint32_t scale = 0x80000000u / totalCount_;
    for (std::uint32_t k = 0; k < symbols_; ++k)
    {
      distribution_[k] = (scale * sum) >> (31 - kSymbolLengthShift);
      sum += count_[k];
      if (tableSize_)
      {
        const std::uint32_t w = distribution_[k] >> tableShift_;
        while (s < w)
          table_[++s] = k - 1;
      }
    }
    if (tableSize_)
    {
      table_[0] = 0;
      while (s <= tableSize_)
        table_[++s] = symbols_ - 1;
    }
    updateCycle_ = (5 * updateCycle_) >> 2;
    const std::uint32_t maxCycle = (symbols_ + 6) << 3;
    if (updateCycle_ > maxCycle)
      updateCycle_ = maxCycle;
    untilUpdate_ = updateCycle_;
  }

  std::uint32_t symbols() const { return symbols_; }

private:
  friend class ArithmeticDecoder;
  friend class ArithmeticEncoder;
  std::vector<std::uint32_t> distribution_, count_, table_;
  std::uint32_t symbols_ = 0, last_ = 0, totalCount_ = 0, updateCycle_ = 0, untilUpdate_ = 0;
  std::uint32_t tableSize_ = 0, tableShift_ = 0;
};

/// Decodes one arithmetic-coded stream held in memory.
class ArithmeticDecoder
{
public:
  /// Starts on `size` bytes at `data` (reads the first four).
  void init(const std::uint8_t* data, std::size_t size)
  {
    at_ = data;
    end_ = data + size;
    overrun_ = 0;
    broken_ = false;
    length_ = kMaxLength;
    value_ = 0;
    for (int i = 0; i < 4; ++i)
      value_ = (value_ << 8) | nextByte();
  }
  /// A decoder over nothing: every read is an overrun.
  void clear() { init(nullptr, 0); }

  std::uint32_t decodeBit(BitModel& m)
  {
    const std::uint32_t x = m.bit0Prob * (length_ >> kBitLengthShift);
    std::uint32_t sym;
    if (value_ < x)
    {
      sym = 0;
      length_ = x;
      ++m.bit0Count;
    }
    else
    {
      sym = 1;
      value_ -= x;
      length_ -= x;
    }
    if (length_ < kMinLength)
      renormalise();
    if (--m.untilUpdate == 0)
      m.update();
    return sym;
  }

  std::uint32_t decodeSymbol(SymbolModel& m)
  {
    std::uint32_t n, sym, x, y = length_;
    if (m.tableSize_)
    {
      const std::uint32_t dv = value_ / (length_ >>= kSymbolLengthShift);
      std::uint32_t t = dv >> m.tableShift_;
      if (t > m.tableSize_) // only a corrupt stream gets here
        t = m.tableSize_;
      sym = m.table_[t];
      n = m.table_[t + 1] + 1;
      while (n > sym + 1)
      {
        const std::uint32_t k = (sym + n) >> 1;
        if (m.distribution_[k] > dv)
          n = k;
        else
          sym = k;
      }
      x = m.distribution_[sym] * length_;
      if (sym != m.last_)
        y = m.distribution_[sym + 1] * length_;
    }
    else
    {
      x = sym = 0;
      length_ >>= kSymbolLengthShift;
      n = m.symbols_;
      std::uint32_t k = n >> 1;
      do
      {
        const std::uint32_t z = length_ * m.distribution_[k];
        if (z > value_)
        {
          n = k;
          y = z;
        }
        else
        {
          sym = k;
          x = z;
        }
      } while ((k = (sym + n) >> 1) != sym);
    }
    value_ -= x;
    length_ = y - x;
    if (length_ < kMinLength)
      renormalise();
    ++m.count_[sym];
    if (--m.untilUpdate_ == 0)
      m.update();
    return sym;
  }

  /// `bits` (1-32) raw bits.
  std::uint32_t readBits(int bits)
  {
    if (bits > 19)
    {
      const std::uint32_t low = readShort();
      return (readBits(bits - 16) << 16) | low;
    }
    const std::uint32_t sym = value_ / (length_ >>= bits);
    value_ -= length_ * sym;
    if (length_ < kMinLength)
      renormalise();
    return sym & ((1u << bits) - 1);
  }
  std::uint32_t readShort()
  {
    const std::uint32_t sym = value_ / (length_ >>= 16);
    value_ -= length_ * sym;
    if (length_ < kMinLength)
      renormalise();
    return sym & 0xffffu;
  }
  std::uint32_t readInt()
  {
    const std::uint32_t low = readShort();
    return (readShort() << 16) | low;
  }

  /// Bytes asked for beyond the end of the stream (0 for a well-formed one).
  std::size_t overrun() const { return overrun_; }
  /// True once the interval collapsed, which only a corrupt stream causes.
  bool broken() const { return broken_; }

private:
  std::uint32_t nextByte()
  {
    if (at_ < end_)
      return *at_++;
    ++overrun_;
    return 0;
  }
  void renormalise()
  {
    if (length_ == 0)
    {
      broken_ = true;
      length_ = kMaxLength;
      return;
    }
    do
    {
      value_ = (value_ << 8) | nextByte();
    } while ((length_ <<= 8) < kMinLength);
  }

  const std::uint8_t* at_ = nullptr;
  const std::uint8_t* end_ = nullptr;
  std::uint32_t value_ = 0, length_ = kMaxLength;
  std::size_t overrun_ = 0;
  bool broken_ = false;
};

/// Encodes one arithmetic-coded stream into memory; the mirror of ArithmeticDecoder. A carry
/// runs back through the bytes already written (they stay in memory until done()).
class ArithmeticEncoder
{
public:
  void init(std::vector<std::uint8_t>& out)
  {
    out_ = &out;
    out.clear();
    base_ = 0;
    length_ = kMaxLength;
  }

  void encodeBit(BitModel& m, std::uint32_t sym)
  {
    const std::uint32_t x = m.bit0Prob * (length_ >> kBitLengthShift);
    if (sym == 0)
    {
      length_ = x;
      ++m.bit0Count;
    }
    else
    {
      add(x);
      length_ -= x;
    }
    if (length_ < kMinLength)
      renormalise();
    if (--m.untilUpdate == 0)
      m.update();
  }

  void encodeSymbol(SymbolModel& m, std::uint32_t sym)
  {
    if (sym == m.last_)
    {
      const std::uint32_t x = m.distribution_[sym] * (length_ >> kSymbolLengthShift);
      add(x);
      length_ -= x;
    }
    else
    {
      const std::uint32_t x = m.distribution_[sym] * (length_ >>= kSymbolLengthShift);
      add(x);
      length_ = m.distribution_[sym + 1] * length_ - x;
    }
    if (length_ < kMinLength)
      renormalise();
    ++m.count_[sym];
    if (--m.untilUpdate_ == 0)
      m.update();
  }

  void writeBits(int bits, std::uint32_t sym)
  {
    if (bits > 19)
    {
      writeShort(sym & 0xffffu);
      sym >>= 16;
      bits -= 16;
    }
    add(sym * (length_ >>= bits));
    if (length_ < kMinLength)
      renormalise();
  }
  void writeShort(std::uint32_t sym)
  {
    add(sym * (length_ >>= 16));
    if (length_ < kMinLength)
      renormalise();
  }
  void writeInt(std::uint32_t sym)
  {
    writeShort(sym & 0xffffu);
    writeShort(sym >> 16);
  }

  /// Flushes the interval and pads so that the decoder's look-ahead stays inside the stream.
  void done()
  {
    bool anotherByte = true;
    if (length_ > 2 * kMinLength)
    {
      add(kMinLength);
      length_ = kMinLength >> 1;
    }
    else
    {
      add(kMinLength >> 1);
      length_ = kMinLength >> 9;
      anotherByte = false;
    }
    renormalise();
    out_->push_back(0);
    out_->push_back(0);
    if (anotherByte)
      out_->push_back(0);
  }

private:
  void add(std::uint32_t x)
  {
    const std::uint32_t before = base_;
    base_ += x;
    if (base_ < before) // carry into the bytes written
      for (auto i = out_->size(); i-- > 0;)
        if (++(*out_)[i] != 0)
          break;
  }
  void renormalise()
  {
    do
    {
      out_->push_back(static_cast<std::uint8_t>(base_ >> 24));
      base_ <<= 8;
    } while ((length_ <<= 8) < kMinLength);
  }

  std::vector<std::uint8_t>* out_ = nullptr;
  std::uint32_t base_ = 0, length_ = kMaxLength;
};

/// Codes an integer as a correction to a prediction, with `contexts` sets of bucket models.
/// `bits` is the width of the values (the correction wraps modulo 2^bits); `bitsHigh` is how many
/// of a correction's bits are entropy-coded, the rest being raw.
class IntegerCoder
{
public:
  IntegerCoder(std::uint32_t bits = 16, std::uint32_t contexts = 1,
                      std::uint32_t bitsHigh = 8)
    : contexts_(contexts)
    , bitsHigh_(bitsHigh)
  {
    if (bits && bits < 32)
    {
      corrBits_ = bits;
      corrRange_ = 1u << bits;
      corrMin_ = -static_cast<std::int32_t>(corrRange_ / 2);
    }
    else
    {
      corrBits_ = 32;
      corrRange_ = 0;
      corrMin_ = INT32_MIN;
    }
    buckets_.reserve(contexts);
    for (std::uint32_t i = 0; i < contexts; ++i)
      buckets_.emplace_back(corrBits_ + 1);
    corrector_.reserve(corrBits_ + 1);
    corrector_.emplace_back(2); // slot 0 unused: k = 0 is coded by a bit model
    for (std::uint32_t i = 1; i <= corrBits_; ++i)
      corrector_.emplace_back(i <= bitsHigh_ ? (1u << i) : (1u << bitsHigh_));
  }

  void init()
  {
    for (auto& m : buckets_)
      m.init();
    bit0_.init();
    for (std::uint32_t i = 1; i <= corrBits_; ++i)
      corrector_[i].init();
    k_ = 0;
  }

  std::int32_t decompress(ArithmeticDecoder& dec, std::int32_t pred, std::uint32_t context = 0)
  {
    const std::int32_t corr = readCorrector(dec, buckets_[context < contexts_ ? context : 0]);
    std::int32_t real = static_cast<std::int32_t>(static_cast<std::uint32_t>(pred) +
                                                  static_cast<std::uint32_t>(corr));
    if (corrRange_)
    {
      if (real < 0)
        real = static_cast<std::int32_t>(static_cast<std::uint32_t>(real) + corrRange_);
      else if (static_cast<std::uint32_t>(real) >= corrRange_)
        real = static_cast<std::int32_t>(static_cast<std::uint32_t>(real) - corrRange_);
    }
    return real;
  }

  void compress(ArithmeticEncoder& enc, std::int32_t pred, std::int32_t real,
                std::uint32_t context = 0)
  {
    std::int32_t corr = static_cast<std::int32_t>(static_cast<std::uint32_t>(real) -
                                                  static_cast<std::uint32_t>(pred));
    if (corrRange_)
    {
      const std::int32_t corrMax = static_cast<std::int32_t>(corrMin_ + corrRange_ - 1);
      if (corr < corrMin_)
        corr = static_cast<std::int32_t>(static_cast<std::uint32_t>(corr) + corrRange_);
      else if (corr > corrMax)
        corr = static_cast<std::int32_t>(static_cast<std::uint32_t>(corr) - corrRange_);
    }
    writeCorrector(enc, corr, buckets_[context < contexts_ ? context : 0]);
  }

  /// The bucket of the last correction: how many bits it needed.
  std::uint32_t k() const { return k_; }

private:
  std::int32_t readCorrector(ArithmeticDecoder& dec, SymbolModel& bucket)
  {
    k_ = dec.decodeSymbol(bucket);
    if (k_ == 0)
      return static_cast<std::int32_t>(dec.decodeBit(bit0_));
    if (k_ >= 32)
      return corrMin_;
    std::uint32_t c;
    if (k_ <= bitsHigh_)
      c = dec.decodeSymbol(corrector_[k_]);
    else
    {
      const std::uint32_t low = k_ - bitsHigh_;
      c = dec.decodeSymbol(corrector_[k_]);
      c = (c << low) | dec.readBits(static_cast<int>(low));
    }
    // c in [0, 2^k): the upper half are the positive corrections 2^(k-1)..2^k - 1, the lower
    // half the negative ones -(2^k - 1)..-2^(k-1).
    if (c >= (1u << (k_ - 1)))
      return static_cast<std::int32_t>(c + 1);
    return static_cast<std::int32_t>(c - ((1u << k_) - 1));
  }

  void writeCorrector(ArithmeticEncoder& enc, std::int32_t c, SymbolModel& bucket)
  {
    // k: the tightest interval [-(2^k - 1), 2^k] holding c.
    std::uint32_t c1 = c <= 0 ? 0u - static_cast<std::uint32_t>(c) : static_cast<std::uint32_t>(c) - 1;
    k_ = 0;
    while (c1)
    {
      c1 >>= 1;
      ++k_;
    }
    enc.encodeSymbol(bucket, k_);
    if (k_ == 0)
    {
      enc.encodeBit(bit0_, static_cast<std::uint32_t>(c));
      return;
    }
    if (k_ >= 32)
      return;
    // Into [0, 2^k): negatives to the lower half, positives to the upper.
    std::uint32_t u = c < 0 ? static_cast<std::uint32_t>(c) + ((1u << k_) - 1)
                            : static_cast<std::uint32_t>(c) - 1;
    if (k_ <= bitsHigh_)
      enc.encodeSymbol(corrector_[k_], u);
    else
    {
      const std::uint32_t low = k_ - bitsHigh_;
      enc.encodeSymbol(corrector_[k_], u >> low);
      enc.writeBits(static_cast<int>(low), u & ((1u << low) - 1));
    }
  }

  std::uint32_t contexts_, bitsHigh_, corrBits_ = 0, corrRange_ = 0, k_ = 0;
  std::int32_t corrMin_ = 0;
  std::vector<SymbolModel> buckets_;
  BitModel bit0_;
  std::vector<SymbolModel> corrector_;
};

/// The running median of the last five values, LASzip's predictor of coordinate differences.
struct StreamingMedian5
{
  std::array<std::int32_t, 5> v{};
  bool high = true;

  void init()
  {
    v = {};
    high = true;
  }
  std::int32_t get() const { return v[2]; }
  void add(std::int32_t x)
  {
    if (high)
    {
      if (x < v[2])
      {
        v[4] = v[3];
        v[3] = v[2];
        if (x < v[0])
        {
          v[2] = v[1];
          v[1] = v[0];
          v[0] = x;
        }
        else if (x < v[1])
        {
          v[2] = v[1];
          v[1] = x;
        }
        else
          v[2] = x;
      }
      else
      {
        if (x < v[3])
        {
          v[4] = v[3];
          v[3] = x;
        }
        else
          v[4] = x;
        high = false;
      }
    }
    else
    {
      if (v[2] < x)
      {
        v[0] = v[1];
        v[1] = v[2];
        if (v[4] < x)
        {
          v[2] = v[3];
          v[3] = v[4];
          v[4] = x;
        }
        else if (v[3] < x)
        {
          v[2] = v[3];
          v[3] = x;
        }
        else
          v[2] = x;
      }
      else
      {
        if (v[1] < x)
        {
          v[0] = v[1];
          v[1] = x;
        }
        else
          v[0] = x;
        high = true;
      }
    }
  }
};

} // namespace trestle::laz

/* Reading a fuzzer's input bytes (fuzz_input.h). */
#include "fuzz_input.h"

#include <float.h>
#include <math.h>
#include <string.h>

int fuzz_has_more(const fuzz_input *in)
{
    return in->pos < in->size;
}

uint8_t fuzz_byte(fuzz_input *in)
{
    return in->pos < in->size ? in->data[in->pos++] : 0;
}

uint16_t fuzz_u16(fuzz_input *in)
{
    uint16_t low = fuzz_byte(in);
    return (uint16_t)(low | (uint16_t)fuzz_byte(in) << 8);
}

static uint32_t fuzz_u32(fuzz_input *in)
{
    uint32_t low = fuzz_u16(in);
    return low | (uint32_t)fuzz_u16(in) << 16;
}

uint64_t fuzz_u64(fuzz_input *in)
{
    uint64_t low = fuzz_u32(in);
    return low | (uint64_t)fuzz_u32(in) << 32;
}

static double double_from_bits(uint64_t bits)
{
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

/* typical * m * 10^e with |m| < 2 and e in [-4, 4]; the selector's top bit is the sign. */
static double scaled(fuzz_input *in, double typical, uint8_t selector)
{
    int exponent = (int)(fuzz_byte(in) % 9) - 4;
    double mantissa = (double)fuzz_u16(in) / 32768.0;
    if (selector & 0x80)
        mantissa = -mantissa;
    return typical * mantissa * pow(10.0, exponent);
}

double fuzz_double(fuzz_input *in, double typical)
{
    uint8_t selector = fuzz_byte(in);
    switch (selector % 32) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2: return NAN;
    case 3: return INFINITY;
    case 4: return -INFINITY;
    case 5: return DBL_MAX;
    case 6: return DBL_MIN;
    case 7: return 4.9406564584124654e-324; /* the smallest subnormal */
    case 8: return -typical;
    case 9: return 1.0;
    case 10: return -1.0;
    case 11: return double_from_bits(fuzz_u64(in));
    case 12: return typical * (1.0 + DBL_EPSILON);
    case 13: return 1e300;
    case 14: return -DBL_MAX;
    case 15: return typical * 1e-12;
    default: return scaled(in, typical, selector);
    }
}

double fuzz_near(fuzz_input *in, double typical)
{
    if (fuzz_byte(in) < 200)
        return typical * (0.5 + 1.5 * (double)fuzz_byte(in) / 255.0);
    return fuzz_double(in, typical);
}

size_t fuzz_index(fuzz_input *in, size_t n)
{
    uint8_t selector = fuzz_byte(in);
    if (selector == 255)
        return SIZE_MAX;
    if (selector == 254)
        return n;
    if (selector == 253)
        return SIZE_MAX / 4 + 1; /* 2^62 on 64-bit machines */
    return n ? (size_t)fuzz_byte(in) % (n + 2) : (size_t)fuzz_byte(in) % 3;
}

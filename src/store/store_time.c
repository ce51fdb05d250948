/*
 * store_time.c: ISO 8601 time stamps of the store, to and from seconds since
 * 1970-01-01T00:00:00 (proleptic Gregorian calendar, no time zones: every
 * stamp is taken as UTC, so differences and order are exact).
 *
 * Days from a civil date: H. Hinnant, "chrono-Compatible Low-Level Date
 * Algorithms" (days_from_civil / civil_from_days), valid for all years here.
 */
#include <stdio.h>
#include <string.h>

#include "vibra/store/store.h"

static long long days_from_civil(long long y, unsigned m, unsigned d)
{
    y -= m <= 2;
    long long era = (y >= 0 ? y : y - 399) / 400;
    unsigned yoe = (unsigned)(y - era * 400);
    unsigned doy = (153 * (m + (m > 2 ? -3u : 9u)) + 2) / 5 + d - 1;
    unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + (long long)doe - 719468;
}

static void civil_from_days(long long z, long long *y, unsigned *m, unsigned *d)
{
    z += 719468;
    long long era = (z >= 0 ? z : z - 146096) / 146097;
    unsigned doe = (unsigned)(z - era * 146097);
    unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    unsigned mp = (5 * doy + 2) / 153;
    *d = doy - (153 * mp + 2) / 5 + 1;
    *m = mp < 10 ? mp + 3 : mp - 9;
    *y = (long long)yoe + era * 400 + (*m <= 2);
}

static int is_leap(long long y)
{
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

/* n decimal digits at s into *v; 0 when any is not a digit. */
static int digits(const char *s, int n, unsigned *v)
{
    *v = 0;
    for (int i = 0; i < n; i++) {
        if (s[i] < '0' || s[i] > '9') return 0;
        *v = *v * 10 + (unsigned)(s[i] - '0');
    }
    return 1;
}

int vb_time_parse(const char *text, long long *seconds, char canon[20], vb_error *err)
{
    static const unsigned mdays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    unsigned y, mo, d, h = 0, mi = 0, s = 0;
    size_t n = text ? strlen(text) : 0;
    int ok = n >= 10 && digits(text, 4, &y) && text[4] == '-' && digits(text + 5, 2, &mo) &&
             text[7] == '-' && digits(text + 8, 2, &d);
    const char *t = text + 10;
    if (ok && n > 10) {
        char sep = n >= 19 ? t[3] : '\0'; /* t[3] lies past the end of a shorter text */
        ok = n >= 19 && (t[0] == 'T' || t[0] == ' ') && digits(t + 1, 2, &h) &&
             (sep == ':' || sep == '-') && digits(t + 4, 2, &mi) && t[6] == sep &&
             digits(t + 7, 2, &s) && (n == 19 || (n == 20 && t[9] == 'Z'));
    }
    ok = ok && y >= 1 && mo >= 1 && mo <= 12 && d >= 1 && h <= 23 && mi <= 59 && s <= 59 &&
         d <= mdays[mo - 1] + (mo == 2 && is_leap(y));
    if (!ok)
        return vb_error_set(err, VB_EINVAL,
                            "time stamp '%.64s' is not an ISO 8601 date and time "
                            "(YYYY-MM-DDTHH:MM:SS, or with '-' for ':')",
                            text ? text : "");
    *seconds = days_from_civil(y, mo, d) * 86400 + h * 3600 + mi * 60 + s;
    if (canon) vb_time_format(*seconds, canon);
    return VB_OK;
}

void vb_time_format(long long seconds, char out[20])
{
    long long days = seconds >= 0 ? seconds / 86400 : -((-seconds + 86399) / 86400);
    long long rem = seconds - days * 86400, y;
    unsigned m, d;
    civil_from_days(days, &y, &m, &d);
    if (y < 0 || y > 9999) y = y < 0 ? 0 : 9999;
    snprintf(out, 20, "%04lld-%02u-%02uT%02lld:%02lld:%02lld", y, m, d, rem / 3600, rem / 60 % 60,
             rem % 60);
}

/*
 * trend_sql_internal.h: the SQL of the trend and alarm queries (trend.c,
 * trend_rules.c, alarm.c), in one place so that tests/store/test_trend.c can
 * check with EXPLAIN QUERY PLAN that each one is a search of the covering
 * index value_trend(point_id, quantity, taken_s, value) and never a scan.
 * Every value is a bound parameter.
 */
#ifndef VIBRA_TREND_SQL_INTERNAL_H
#define VIBRA_TREND_SQL_INTERNAL_H

/* Measurements of a point and quantity: all, and those before a time. */
#define TREND_SQL_COUNT "SELECT count(*) FROM value WHERE point_id = ? AND quantity = ?"
#define TREND_SQL_COUNT_BEFORE                                                                     \
    "SELECT count(*) FROM value WHERE point_id = ? AND quantity = ? AND taken_s < ?"
/* The first `count` values (the baseline). */
#define TREND_SQL_BASELINE                                                                         \
    "SELECT value FROM value WHERE point_id = ? AND quantity = ? ORDER BY taken_s LIMIT ?"
/* The history since a time, oldest first. */
#define TREND_SQL_SAMPLES                                                                          \
    "SELECT measurement_id, taken_s, value FROM value WHERE point_id = ? AND quantity = ? "        \
    "AND taken_s >= ? ORDER BY taken_s"
/* The latest k values, newest first (the projection's fit). */
#define TREND_SQL_LATEST                                                                           \
    "SELECT taken_s, value FROM value WHERE point_id = ? AND quantity = ? "                        \
    "ORDER BY taken_s DESC LIMIT ?"
/* The whole history newest first (alarms stop at the first value below alert). */
#define TREND_SQL_NEWEST                                                                           \
    "SELECT taken_s, value FROM value WHERE point_id = ? AND quantity = ? ORDER BY taken_s DESC"
/* The next quantity stored for a point after a name. */
#define TREND_SQL_NEXT_QUANTITY                                                                    \
    "SELECT quantity FROM value WHERE point_id = ? AND quantity > ? ORDER BY quantity LIMIT 1"

#endif

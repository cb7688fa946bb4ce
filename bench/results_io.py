"""Writing a benchmark's rows: CSV (one row per line, the first row's keys as columns) and JSON
(the command, the date and the rows). Shared by the scripts of bench/."""
import csv, json, sys, time


def write_rows(rows, csv_path="", json_path=""):
    if csv_path and rows:
        with open(csv_path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    if json_path:
        with open(json_path, "w") as f:
            json.dump({"command": sys.argv, "date": time.strftime("%Y-%m-%d %H:%M:%S"), "rows": rows}, f, indent=1)

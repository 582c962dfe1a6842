target_sources(vbi PRIVATE history_csv.c summary_json.c run_write.c)

"""pmvs_report: figures, video and HTML for pmvs run directories (docs/report.md).

Importable pieces (also for campaign reports):
  data.load_run(run_dir) -> Run            summary.json + log.csv (+ frame lists)
  figures.plot_*(ax, run, ...)             one Fig. 2 panel drawn into a given axes
  figures.write_panels(run, out_dir)       fig2a..fig2f as PNG and PDF
  figures.write_fig2(run, out_dir)         the 2x3 composed figure
  figures.write_montage(run, out_dir)      frames and |I - I*| images
  video.write_video(run, out_path)         camera view | overview camera, H.264
  html.write_html(run, report_dir, files)  report.html
  campaign.write_campaign_plots(dir)       success_vs_displacement.png of a campaign folder
"""
import matplotlib

matplotlib.use("Agg")

<robot name="empty"></robot>
